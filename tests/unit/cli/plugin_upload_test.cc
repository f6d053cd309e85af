#include "clients/cli/plugin_upload.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::cli {
namespace {

// A file name unique to the running test and process.
std::string UniqueFileName(const std::string& name) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return absl::StrCat(test->test_suite_name(), "_", test->name(), "_", ::getpid(), "_", name);
}

std::string TempPath(const std::string& name) {
  return absl::StrCat(::testing::TempDir(), "/", UniqueFileName(name));
}

std::string WriteFile(const std::string& name, const std::string& contents) {
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

// SHA-256("abc"), the FIPS 180-4 example.
constexpr char kAbcSha256[] = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";

TEST(ReadPluginFileTest, BytesNameAndSha256) {
  const std::string path = WriteFile("libabc.so", "abc");
  absl::StatusOr<PluginFile> file = ReadPluginFile(path);
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_EQ(file->bytes, "abc");
  EXPECT_EQ(file->file_name, UniqueFileName("libabc.so"));
  EXPECT_EQ(file->sha256, kAbcSha256);
}

TEST(ReadPluginFileTest, MissingEmptyAndDirectoryAreErrorsNamingThePath) {
  const std::string missing = TempPath("missing.so");
  absl::StatusOr<PluginFile> file = ReadPluginFile(missing);
  EXPECT_EQ(file.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(file.status().message().find(missing), std::string::npos);
  file = ReadPluginFile(WriteFile("empty.so", ""));
  EXPECT_EQ(file.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(file.status().message().find("empty"), std::string::npos);
  file = ReadPluginFile(::testing::TempDir());
  EXPECT_EQ(file.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(UploadHeaderTest, KeepsTheCallersFieldsAndAddsTheFile) {
  PluginFile file{"libx.so", "abcde", "ff"};
  v1::SubmitPluginHeader header;
  header.set_suite("s");
  header.set_trained_on("a2-train");
  header = UploadHeader(header, file);
  EXPECT_EQ(header.suite(), "s");
  EXPECT_EQ(header.trained_on(), "a2-train");
  EXPECT_EQ(header.file_name(), "libx.so");
  EXPECT_EQ(header.size_bytes(), 5);
  EXPECT_EQ(header.sha256(), "ff");
}

TEST(StreamUploadTest, HeaderThenChunksOfAtMostTheChunkSize) {
  // 5 bytes in chunks of 2: "ab", "cd", "e".
  PluginFile file{"libx.so", "abcde", "ff"};
  v1::SubmitPluginHeader header;
  header.set_suite("s");
  std::vector<v1::SubmitPluginRequest> sent;
  ASSERT_TRUE(StreamUpload(
                  header, file,
                  [&sent](const v1::SubmitPluginRequest& part) {
                    sent.push_back(part);
                    return true;
                  },
                  2)
                  .ok());
  ASSERT_EQ(sent.size(), 4u);
  ASSERT_TRUE(sent[0].has_header());
  EXPECT_EQ(sent[0].header().suite(), "s");
  EXPECT_EQ(sent[1].chunk(), "ab");
  EXPECT_EQ(sent[2].chunk(), "cd");
  EXPECT_EQ(sent[3].chunk(), "e");
}

TEST(StreamUploadTest, DefaultChunkIsOneMebibyte) {
  // 1 MiB + 1 byte: a full chunk of 1,048,576 bytes and one of 1 byte.
  PluginFile file{"libx.so", std::string((1 << 20) + 1, 'x'), "ff"};
  std::vector<size_t> sizes;
  ASSERT_TRUE(
      StreamUpload(v1::SubmitPluginHeader(), file, [&sizes](const v1::SubmitPluginRequest& part) {
        if (!part.has_header()) sizes.push_back(part.chunk().size());
        return true;
      }).ok());
  EXPECT_EQ(sizes, (std::vector<size_t>{1048576, 1}));
}

TEST(StreamUploadTest, BrokenStreamStopsWithUnavailable) {
  PluginFile file{"libx.so", "abcde", "ff"};
  int writes = 0;
  const absl::Status status = StreamUpload(
      v1::SubmitPluginHeader(), file,
      [&writes](const v1::SubmitPluginRequest&) { return ++writes < 2; }, 2);
  EXPECT_EQ(status.code(), absl::StatusCode::kUnavailable);
  EXPECT_NE(status.message().find("byte 0 of 5"), std::string::npos) << status;
  EXPECT_EQ(writes, 2);  // the header, then the first chunk that failed
  EXPECT_EQ(
      StreamUpload(
          v1::SubmitPluginHeader(), file, [](const v1::SubmitPluginRequest&) { return true; }, 0)
          .code(),
      absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace trajbench::cli
