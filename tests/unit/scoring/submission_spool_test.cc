#include "server/scoring/submission_spool.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "absl/strings/ascii.h"

namespace trajbench::scoring {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// SHA-256 of "abc" (FIPS 180-4, appendix B.1 example).
constexpr char kAbcSha256[] = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";

std::string Message(const absl::Status& status) { return std::string(status.message()); }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(CheckSubmissionFileNameTest, PlainNamesOnly) {
  EXPECT_TRUE(CheckSubmissionFileName("submission.binproto-00000-of-00002").ok());
  EXPECT_TRUE(CheckSubmissionFileName(std::string(kMaxSpoolFileNameBytes, 'a')).ok());
  for (const std::string& name :
       {std::string(), std::string(".."), std::string("../x.parquet"), std::string("a/b"),
        std::string("/etc"), std::string("a..b"), std::string("a\0b", 3),
        std::string(kMaxSpoolFileNameBytes + 1, 'a')}) {
    const absl::Status status = CheckSubmissionFileName(name);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << name;
    EXPECT_THAT(Message(status), HasSubstr("file.name")) << name;
  }
}

TEST(SubmissionSpoolTest, KeepsCheckedFilesAndRemovesTheDirectory) {
  std::string directory;
  {
    absl::StatusOr<std::unique_ptr<SubmissionSpool>> spool = SubmissionSpool::Create(100);
    ASSERT_TRUE(spool.ok()) << spool.status();
    directory = (*spool)->directory();
    EXPECT_TRUE(fs::is_directory(directory));
    ASSERT_TRUE((*spool)->BeginFile("a.binproto", 3, kAbcSha256).ok());
    ASSERT_TRUE((*spool)->Append("ab").ok());
    ASSERT_TRUE((*spool)->Append("c").ok());
    // Upper-case hex is the same digest.
    ASSERT_TRUE((*spool)->BeginFile("b.binproto", 3, absl::AsciiStrToUpper(kAbcSha256)).ok());
    ASSERT_TRUE((*spool)->Append("abc").ok());
    ASSERT_TRUE((*spool)->Finish().ok());
    ASSERT_EQ((*spool)->paths().size(), 2u);
    EXPECT_EQ(fs::path((*spool)->paths()[0]).filename(), "a.binproto");
    EXPECT_EQ(fs::path((*spool)->paths()[0]).parent_path(), fs::path(directory));
    EXPECT_EQ(ReadFile((*spool)->paths()[1]), "abc");
  }
  EXPECT_FALSE(fs::exists(directory));
}

TEST(SubmissionSpoolTest, SizeAndHashAreChecked) {
  auto spool = SubmissionSpool::Create(10);
  ASSERT_TRUE(spool.ok());
  // Fewer bytes than announced: found when the next file begins.
  ASSERT_TRUE((*spool)->BeginFile("short", 4, kAbcSha256).ok());
  ASSERT_TRUE((*spool)->Append("abc").ok());
  EXPECT_THAT(Message((*spool)->BeginFile("next", 0, "")), HasSubstr("file.size_bytes"));

  spool = SubmissionSpool::Create(10);
  ASSERT_TRUE((*spool)->BeginFile("long", 2, kAbcSha256).ok());
  EXPECT_THAT(Message((*spool)->Append("abc")), HasSubstr("file.size_bytes"));

  spool = SubmissionSpool::Create(10);
  ASSERT_TRUE((*spool)->BeginFile("bad_hash", 3, kAbcSha256).ok());
  ASSERT_TRUE((*spool)->Append("abd").ok());
  EXPECT_THAT(Message((*spool)->Finish()), HasSubstr("file.sha256"));
}

TEST(SubmissionSpoolTest, LimitOrderAndDuplicatesAreChecked) {
  auto spool = SubmissionSpool::Create(10);
  ASSERT_TRUE(spool.ok());
  EXPECT_THAT(Message((*spool)->Append("x")), HasSubstr("chunk"));
  EXPECT_THAT(Message((*spool)->Finish()), HasSubstr("no file"));
  EXPECT_THAT(Message((*spool)->BeginFile("negative", -1, "")), HasSubstr("file.size_bytes"));

  spool = SubmissionSpool::Create(10);
  ASSERT_TRUE((*spool)->BeginFile("abc", 3, kAbcSha256).ok());
  ASSERT_TRUE((*spool)->Append("abc").ok());
  // 3 + 8 = 11 bytes announced > 10: refused before any byte of the second file.
  const absl::Status limit = (*spool)->BeginFile("eight", 8, "");
  EXPECT_THAT(Message(limit), HasSubstr("file.size_bytes"));
  EXPECT_THAT(Message(limit), HasSubstr("limit of 10 bytes"));

  spool = SubmissionSpool::Create(10);
  ASSERT_TRUE((*spool)->BeginFile("abc", 3, kAbcSha256).ok());
  ASSERT_TRUE((*spool)->Append("abc").ok());
  EXPECT_THAT(Message((*spool)->BeginFile("abc", 0, "")), HasSubstr("announced twice"));
}

}  // namespace
}  // namespace trajbench::scoring
