#include "datasets/waymo/submission_archive.h"

#include <archive.h>
#include <archive_entry.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "datasets/waymo/sim_agents_submission.h"

namespace trajbench::waymo {
namespace {

using ::testing::HasSubstr;

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

struct TarEntry {
  std::string name;
  std::string bytes;
  bool directory = false;
};

// Writes a gzip-compressed tar of `entries` with libarchive's writer.
void WriteTarGz(const std::string& path, const std::vector<TarEntry>& entries) {
  struct archive* writer = archive_write_new();
  ASSERT_EQ(archive_write_add_filter_gzip(writer), ARCHIVE_OK);
  ASSERT_EQ(archive_write_set_format_pax_restricted(writer), ARCHIVE_OK);
  ASSERT_EQ(archive_write_open_filename(writer, path.c_str()), ARCHIVE_OK);
  for (const TarEntry& entry : entries) {
    struct archive_entry* header = archive_entry_new();
    archive_entry_set_pathname(header, entry.name.c_str());
    archive_entry_set_filetype(header, entry.directory ? AE_IFDIR : AE_IFREG);
    archive_entry_set_perm(header, entry.directory ? 0755 : 0644);
    archive_entry_set_size(header, static_cast<la_int64_t>(entry.bytes.size()));
    ASSERT_EQ(archive_write_header(writer, header), ARCHIVE_OK);
    if (!entry.bytes.empty()) {
      ASSERT_EQ(archive_write_data(writer, entry.bytes.data(), entry.bytes.size()),
                static_cast<la_ssize_t>(entry.bytes.size()));
    }
    archive_entry_free(header);
  }
  ASSERT_EQ(archive_write_close(writer), ARCHIVE_OK);
  archive_write_free(writer);
}

// The encoding of a submission holding one scenario with one joint scene of one trajectory.
std::string OneScenarioSubmission(const std::string& scenario_id) {
  SimAgentsSubmission submission;
  submission.submission_type = 1;
  SimAgentsScenarioRollouts& rollouts = submission.scenario_rollouts.emplace_back();
  rollouts.scenario_id = scenario_id;
  SimAgentsTrajectory& trajectory =
      rollouts.joint_scenes.emplace_back().trajectories.emplace_back();
  trajectory.object_id = 7;
  trajectory.x = {1.0f, 2.0f};
  trajectory.y = {3.0f, 4.0f};
  trajectory.z = {0.0f, 0.0f};
  trajectory.heading = {0.5f, 0.5f};
  return EncodeSimAgentsSubmission(submission);
}

// Reads every shard entry of the archive, or the first error.
absl::StatusOr<std::vector<SubmissionArchiveEntry>> ReadAll(const std::string& path,
                                                            uint64_t max_entry_bytes) {
  absl::StatusOr<SubmissionArchiveReader> reader =
      SubmissionArchiveReader::Open(path, max_entry_bytes);
  if (!reader.ok()) return reader.status();
  std::vector<SubmissionArchiveEntry> entries;
  while (true) {
    SubmissionArchiveEntry entry;
    absl::StatusOr<bool> more = reader->Next(&entry);
    if (!more.ok()) return more.status();
    if (!*more) return entries;
    entries.push_back(std::move(entry));
  }
}

TEST(IsSubmissionShardNameTest, AcceptsTheChallengeNamesOnly) {
  // The two namings of reference/waymo.md section 1.
  EXPECT_TRUE(IsSubmissionShardName("submission.binproto"));
  EXPECT_TRUE(IsSubmissionShardName("out/submission.binproto-00000-of-00150"));
  EXPECT_FALSE(IsSubmissionShardName("README.md"));
  EXPECT_FALSE(IsSubmissionShardName(".binproto"));
  EXPECT_FALSE(IsSubmissionShardName("submission.binproto-00000"));
  EXPECT_FALSE(IsSubmissionShardName("submission.binproto-0a-of-00150"));
  EXPECT_FALSE(IsSubmissionShardName("submission.binproto.txt"));
  EXPECT_FALSE(IsSubmissionShardName("dir/._submission.binproto"));
}

TEST(IsSubmissionArchiveNameTest, KnowsTarExtensions) {
  EXPECT_TRUE(IsSubmissionArchiveName("/data/submission.tar.gz"));
  EXPECT_TRUE(IsSubmissionArchiveName("submission.tgz"));
  EXPECT_FALSE(IsSubmissionArchiveName("submission.binproto"));
  EXPECT_FALSE(IsSubmissionArchiveName("submission.gz"));
}

TEST(SubmissionArchiveReaderTest, YieldsTheShardEntriesAndSkipsTheRest) {
  const std::string path = TempPath("archive_two_shards.tar.gz");
  const std::string first = OneScenarioSubmission("scenario-a");
  const std::string second = OneScenarioSubmission("scenario-b");
  WriteTarGz(path, {{"submission/", "", true},
                    {"submission/README", "not a shard", false},
                    {"submission/s.binproto-00000-of-00002", first, false},
                    {"submission/s.binproto-00001-of-00002", second, false}});
  absl::StatusOr<std::vector<SubmissionArchiveEntry>> entries = ReadAll(path, 1 << 20);
  ASSERT_TRUE(entries.ok()) << entries.status();
  ASSERT_EQ(entries->size(), 2u);
  EXPECT_EQ((*entries)[0].name, "submission/s.binproto-00000-of-00002");
  EXPECT_EQ((*entries)[0].bytes, first);
  EXPECT_EQ((*entries)[1].name, "submission/s.binproto-00001-of-00002");
  EXPECT_EQ((*entries)[1].bytes, second);
  absl::StatusOr<SimAgentsSubmission> parsed =
      ParseSimAgentsSubmission((*entries)[1].bytes, (*entries)[1].name);
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  ASSERT_EQ(parsed->scenario_rollouts.size(), 1u);
  EXPECT_EQ(parsed->scenario_rollouts[0].scenario_id, "scenario-b");
  std::remove(path.c_str());
}

TEST(SubmissionArchiveReaderTest, EntryOverTheLimitIsNamed) {
  const std::string path = TempPath("archive_large_entry.tar.gz");
  WriteTarGz(path, {{"small.binproto", std::string(100, 'a'), false},
                    {"large.binproto", std::string(101, 'b'), false}});
  // A limit of 100 bytes admits the first entry (exactly 100) and rejects the second (101).
  absl::StatusOr<SubmissionArchiveReader> reader = SubmissionArchiveReader::Open(path, 100);
  ASSERT_TRUE(reader.ok()) << reader.status();
  SubmissionArchiveEntry entry;
  absl::StatusOr<bool> more = reader->Next(&entry);
  ASSERT_TRUE(more.ok()) << more.status();
  EXPECT_TRUE(*more);
  EXPECT_EQ(entry.bytes.size(), 100u);
  more = reader->Next(&entry);
  ASSERT_FALSE(more.ok());
  EXPECT_EQ(more.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(std::string(more.status().message()), HasSubstr("large.binproto"));
  EXPECT_THAT(std::string(more.status().message()), HasSubstr(path));
  // The reader stays on its error.
  EXPECT_EQ(reader->Next(&entry).status(), more.status());
  std::remove(path.c_str());
}

TEST(SubmissionArchiveReaderTest, CorruptGzipIsNamed) {
  const std::string path = TempPath("archive_corrupt.tar.gz");
  WriteTarGz(path, {{"a.binproto", OneScenarioSubmission("scenario-a"), false}});
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Keep the 10-byte gzip header (so that the filter is recognized) and make every deflate byte
  // 0xFF: the first block then has the reserved block type 11, which no inflater accepts.
  ASSERT_GT(bytes.size(), 20u);
  for (size_t i = 10; i < bytes.size(); ++i) bytes[i] = '\xFF';
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  absl::StatusOr<std::vector<SubmissionArchiveEntry>> entries = ReadAll(path, 1 << 20);
  ASSERT_FALSE(entries.ok());
  EXPECT_EQ(entries.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(std::string(entries.status().message()), HasSubstr(path));
  std::remove(path.c_str());
}

TEST(SubmissionArchiveReaderTest, MissingArchiveIsNotFound) {
  const std::string path = TempPath("no_such_archive.tar.gz");
  absl::StatusOr<SubmissionArchiveReader> reader = SubmissionArchiveReader::Open(path);
  ASSERT_FALSE(reader.ok());
  EXPECT_EQ(reader.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(reader.status().message()), HasSubstr(path));
}

}  // namespace
}  // namespace trajbench::waymo
