// Streams the shards of a WO challenge submission (Sim Agents or motion) that
// `trajbench score --submission` names, one shard's bytes at a time, so that a submission of any
// size is held one shard at a time.
//
// Each path is a shard file (IsSubmissionShardName: *.binproto or *.binproto-N-of-M, read whole,
// at most kMaxSubmissionFileBytes), an archive (IsSubmissionArchiveName: read entry by entry with
// SubmissionArchiveReader, same limit per entry, never unpacked to disk; an archive without any
// shard entry is NotFound), or a directory searched recursively for shard files and archives,
// visited in sorted order. `visit(bytes, source)` is called for each shard in order, with `source`
// naming the file, or the archive and the entry ("archive.tar.gz:entry"); `bytes` may be moved
// from; an error it returns stops the stream and is returned. A path that does not exist is
// NotFound, a file that is neither a shard nor an archive InvalidArgument, a directory without
// either NotFound; reading errors name the file or the entry.
#ifndef TRAJBENCH_SERVER_SCORING_SUBMISSION_SHARD_STREAM_H_
#define TRAJBENCH_SERVER_SCORING_SUBMISSION_SHARD_STREAM_H_

#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace trajbench::scoring {

using SubmissionShardVisitor =
    std::function<absl::Status(std::string& bytes, const std::string& source)>;

absl::Status StreamSubmissionShards(const std::vector<std::string>& paths,
                                    const SubmissionShardVisitor& visit);

}  // namespace trajbench::scoring

#endif  // TRAJBENCH_SERVER_SCORING_SUBMISSION_SHARD_STREAM_H_
