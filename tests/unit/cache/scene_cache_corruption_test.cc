// Corrupted cache files: every failure is a clean error naming the file (and, for a record, the
// scene index), never a crash. The layout offsets used here follow cache_layout.h.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "datasets/cache/cache_layout.h"
#include "datasets/cache/crc32.h"
#include "datasets/cache/scene_cache_reader.h"
#include "datasets/cache/scene_cache_writer.h"
#include "datasets/cache/wire.h"
#include "tests/unit/cache/scene_fixtures.h"

namespace trajbench::cache {
namespace {

using ::testing::HasSubstr;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The tests below rewrite a small file thousands of times; on a disk file system each rewrite
// waits for the block layer, so a memory file system is used when there is one.
std::string ScratchDir() {
  std::error_code error;
  if (std::filesystem::is_directory("/dev/shm", error)) return "/dev/shm/";
  return ::testing::TempDir();
}

class SceneCacheCorruptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    good_path_ = ScratchDir() + "trajbench_cache_good_" + name + ".tbc";
    bad_path_ = ScratchDir() + "trajbench_cache_bad_" + name + ".tbc";
    CacheHeader header;
    header.protocol = "trajbench-homogenize-1";
    header.task = "marginal";
    header.split = "train";
    header.num_history_steps = 4;
    header.horizon_steps = 3;
    absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
        SceneCacheWriter::Create(good_path_, header);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->Append(testing::FullScene("s0")).ok());
    ASSERT_TRUE((*writer)->Append(testing::MinimalScene("s1")).ok());
    ASSERT_TRUE((*writer)->Append(testing::FullScene("s2")).ok());
    ASSERT_TRUE((*writer)->Finish({{"short", 2}}).ok());
    good_ = ReadAll(good_path_);
    ASSERT_GT(good_.size(), kLeadingFixedSize + kFooterSize);
  }

  void TearDown() override {
    std::filesystem::remove(good_path_);
    std::filesystem::remove(bad_path_);
  }

  // The first error from opening `bytes` as a cache and reading every scene, or OK.
  absl::Status OpenAndReadAll(const std::string& bytes) {
    WriteAll(bad_path_, bytes);
    absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(bad_path_);
    if (!reader.ok()) return reader.status();
    for (int64_t i = 0; i < (*reader)->size(); ++i) {
      if (absl::Status status = (*reader)->ReadInput(i).status(); !status.ok()) return status;
      if (absl::Status status = (*reader)->Read(i).status(); !status.ok()) return status;
    }
    return absl::OkStatus();
  }

  uint64_t Fixed64At(size_t offset) const {
    WireReader in(std::string_view(good_).substr(offset, 8), "test");
    return *in.ReadFixed64("u64");
  }
  uint64_t IndexOffset() const { return Fixed64At(good_.size() - kFooterSize); }
  size_t RecordsBegin() const {
    WireReader in(std::string_view(good_).substr(12, 4), "test");
    return kLeadingFixedSize + *in.ReadFixed32("header size") + 4;
  }

  // `good_` with its index replaced by `index` and a matching footer.
  std::string WithIndex(const std::string& index) const {
    std::string bytes = good_.substr(0, IndexOffset());
    WireWriter out(&bytes);
    const uint64_t offset = bytes.size();
    out.PutBytes(index);
    out.PutFixed64(offset);
    out.PutFixed64(index.size());
    out.PutFixed32(Crc32(index));
    out.PutBytes(kFooterMagic);
    return bytes;
  }

  std::string good_path_;
  std::string bad_path_;
  std::string good_;
};

TEST_F(SceneCacheCorruptionTest, TheUncorruptedFileReads) {
  EXPECT_TRUE(OpenAndReadAll(good_).ok());
}

TEST_F(SceneCacheCorruptionTest, EveryFlippedByteFailsCleanly) {
  for (size_t i = 0; i < good_.size(); ++i) {
    std::string bytes = good_;
    bytes[i] = static_cast<char>(bytes[i] ^ 0x04);
    const absl::Status status = OpenAndReadAll(bytes);
    ASSERT_FALSE(status.ok()) << "flipped byte " << i << " of " << good_.size();
    EXPECT_THAT(status.message(), HasSubstr(bad_path_)) << "byte " << i;
  }
}

TEST_F(SceneCacheCorruptionTest, EveryTruncationFailsCleanly) {
  for (size_t size = 0; size < good_.size(); ++size) {
    const absl::Status status = OpenAndReadAll(good_.substr(0, size));
    ASSERT_FALSE(status.ok()) << "truncated to " << size;
    EXPECT_THAT(status.message(), HasSubstr(bad_path_));
  }
}

TEST_F(SceneCacheCorruptionTest, WrongMagic) {
  std::string bytes = good_;
  bytes[0] = 'X';
  const absl::Status status = OpenAndReadAll(bytes);
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(status.message(), HasSubstr("bad magic"));
}

TEST_F(SceneCacheCorruptionTest, FutureVersion) {
  std::string bytes = good_;
  bytes[8] = static_cast<char>(kCacheFormatVersion + 1);  // u32 version after the 8-byte magic
  const absl::Status status = OpenAndReadAll(bytes);
  EXPECT_EQ(status.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(status.message(),
              HasSubstr(absl::StrCat("format version ", kCacheFormatVersion + 1)));
}

TEST_F(SceneCacheCorruptionTest, HeaderByteFlip) {
  std::string bytes = good_;
  bytes[kLeadingFixedSize + 2] ^= 0x01;  // inside the protocol string
  const absl::Status status = OpenAndReadAll(bytes);
  EXPECT_THAT(status.message(), HasSubstr("header checksum mismatch"));
}

TEST_F(SceneCacheCorruptionTest, RecordPayloadFlipNamesTheScene) {
  // Scene 0's record starts right after the header; its input part after the 16-byte prefix.
  std::string bytes = good_;
  bytes[RecordsBegin() + 16 + 5] ^= 0x01;
  WriteAll(bad_path_, bytes);
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(bad_path_);
  ASSERT_TRUE(reader.ok()) << reader.status();  // records are checked when read
  const absl::Status status = (*reader)->Read(0).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(status.message(), HasSubstr("scene 0 ('s0') input: checksum mismatch"));
  EXPECT_TRUE((*reader)->Read(1).ok());
  EXPECT_TRUE((*reader)->Read(2).ok());
}

TEST_F(SceneCacheCorruptionTest, RecordPrefixFlipIsCaughtAgainstTheIndex) {
  std::string bytes = good_;
  bytes[RecordsBegin()] ^= 0x01;  // scene 0's input size
  WriteAll(bad_path_, bytes);
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(bad_path_);
  ASSERT_TRUE(reader.ok());
  const absl::Status status = (*reader)->ReadInput(0).status();
  EXPECT_THAT(status.message(), HasSubstr("scene 0 ('s0'): record sizes"));
}

TEST_F(SceneCacheCorruptionTest, IndexFlip) {
  std::string bytes = good_;
  bytes[IndexOffset() + 1] ^= 0x01;
  const absl::Status status = OpenAndReadAll(bytes);
  EXPECT_THAT(status.message(), HasSubstr("index checksum mismatch"));
}

TEST_F(SceneCacheCorruptionTest, FooterPointingOutsideTheFile) {
  std::string bytes = good_;
  bytes[good_.size() - kFooterSize + 7] = '\x40';  // top byte of the index offset
  const absl::Status status = OpenAndReadAll(bytes);
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(status.message(), HasSubstr("does not end at the footer"));
}

TEST_F(SceneCacheCorruptionTest, IndexEntryOutOfRange) {
  std::string index;
  WireWriter out(&index);
  out.PutVarint(1);  // one scene
  out.PutVarint(0);  // no drop reasons
  out.PutString("s0");
  out.PutVarint(RecordsBegin());
  out.PutVarint(1u << 30);  // input size beyond the records
  out.PutVarint(10);
  const absl::Status status = OpenAndReadAll(WithIndex(index));
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(status.message(), HasSubstr("index entry 0 (scene 's0')"));
  EXPECT_THAT(status.message(), HasSubstr("out of range"));
}

TEST_F(SceneCacheCorruptionTest, AbsurdSceneCount) {
  std::string index;
  WireWriter out(&index);
  out.PutVarint(uint64_t{1} << 50);
  out.PutVarint(0);
  const absl::Status status = OpenAndReadAll(WithIndex(index));
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(status.message(), HasSubstr("scene count"));
  EXPECT_THAT(status.message(), HasSubstr("exceeds the limit"));
}

TEST_F(SceneCacheCorruptionTest, AbsurdHeaderSize) {
  std::string bytes = good_;
  bytes[15] = '\x7f';  // top byte of the u32 header size
  const absl::Status status = OpenAndReadAll(bytes);
  EXPECT_EQ(status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(status.message(), HasSubstr("header size"));
}

TEST_F(SceneCacheCorruptionTest, EmptyAndTinyFiles) {
  EXPECT_THAT(OpenAndReadAll("").message(), HasSubstr("too short"));
  EXPECT_THAT(OpenAndReadAll(std::string(kCacheMagic)).message(), HasSubstr("too short"));
}

}  // namespace
}  // namespace trajbench::cache
