#include "datasets/argoverse2/page_decompression.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

#include <cstdint>
#include <string>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::HasSubstr;

std::vector<uint8_t> Bytes(const std::string& text) {
  return std::vector<uint8_t>(text.begin(), text.end());
}

const std::string kText = "trajbench trajbench trajbench parquet pages";

TEST(DecompressPageTest, UncompressedIsTheIdentity) {
  absl::StatusOr<std::vector<uint8_t>> out =
      DecompressPage(CompressionCodec::kUncompressed, Bytes("abc"), 3, 0);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(*out, Bytes("abc"));
  EXPECT_FALSE(DecompressPage(CompressionCodec::kUncompressed, Bytes("abc"), 4, 0).ok());
}

// Snappy: preamble ULEB128 5, literal tag (5 - 1) << 2 = 0x10, then the literal.
TEST(DecompressPageTest, SnappyHandBuiltLiteral) {
  const std::vector<uint8_t> stream = {0x05, 0x10, 'h', 'e', 'l', 'l', 'o'};
  absl::StatusOr<std::vector<uint8_t>> out =
      DecompressPage(CompressionCodec::kSnappy, stream, 5, 0);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(*out, Bytes("hello"));
}

TEST(DecompressPageTest, SnappyRejectsPreambleMismatch) {
  const std::vector<uint8_t> stream = {0x05, 0x10, 'h', 'e', 'l', 'l', 'o'};
  absl::StatusOr<std::vector<uint8_t>> out =
      DecompressPage(CompressionCodec::kSnappy, stream, 6, 77);
  ASSERT_FALSE(out.ok());
  EXPECT_THAT(out.status().message(), HasSubstr("offset 77: SNAPPY"));
  EXPECT_THAT(out.status().message(), HasSubstr("preamble says 5"));
}

TEST(DecompressPageTest, SnappyRejectsCopyBeforeAnyOutput) {
  // Copy with 1-byte offset (tag 0x01: length 4, offset 16) while nothing has been written.
  const std::vector<uint8_t> stream = {0x04, 0x01, 0x10};
  EXPECT_FALSE(DecompressPage(CompressionCodec::kSnappy, stream, 4, 0).ok());
}

TEST(DecompressPageTest, GzipStreamFromZlib) {
  z_stream stream{};
  ASSERT_EQ(deflateInit2(&stream, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::vector<uint8_t> in = Bytes(kText);
  std::vector<uint8_t> compressed(256);
  stream.next_in = in.data();
  stream.avail_in = in.size();
  stream.next_out = compressed.data();
  stream.avail_out = compressed.size();
  ASSERT_EQ(deflate(&stream, Z_FINISH), Z_STREAM_END);
  compressed.resize(compressed.size() - stream.avail_out);
  deflateEnd(&stream);
  ASSERT_EQ(compressed[0], 0x1F);  // gzip magic

  absl::StatusOr<std::vector<uint8_t>> out =
      DecompressPage(CompressionCodec::kGzip, compressed, kText.size(), 0);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(*out, in);
  EXPECT_FALSE(DecompressPage(CompressionCodec::kGzip, compressed, kText.size() - 1, 0).ok());
  EXPECT_FALSE(DecompressPage(CompressionCodec::kGzip, compressed, kText.size() + 1, 0).ok());
  compressed.resize(compressed.size() / 2);
  EXPECT_FALSE(DecompressPage(CompressionCodec::kGzip, compressed, kText.size(), 0).ok());
}

TEST(DecompressPageTest, ZstdFrameFromLibzstd) {
  std::vector<uint8_t> compressed(ZSTD_compressBound(kText.size()));
  const size_t size =
      ZSTD_compress(compressed.data(), compressed.size(), kText.data(), kText.size(), 3);
  ASSERT_FALSE(ZSTD_isError(size));
  compressed.resize(size);
  absl::StatusOr<std::vector<uint8_t>> out =
      DecompressPage(CompressionCodec::kZstd, compressed, kText.size(), 0);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(*out, Bytes(kText));
  absl::StatusOr<std::vector<uint8_t>> wrong =
      DecompressPage(CompressionCodec::kZstd, compressed, kText.size() + 3, 0);
  ASSERT_FALSE(wrong.ok());
  EXPECT_THAT(wrong.status().message(), HasSubstr("ZSTD"));
  EXPECT_FALSE(DecompressPage(CompressionCodec::kZstd, Bytes("not zstd"), 8, 0).ok());
}

// LZ4 block: token 0x50 = 5 literals and no match (the last sequence), then the literals.
TEST(DecompressPageTest, Lz4RawHandBuiltBlock) {
  const std::vector<uint8_t> block = {0x50, 'h', 'e', 'l', 'l', 'o'};
  absl::StatusOr<std::vector<uint8_t>> out = DecompressPage(CompressionCodec::kLz4Raw, block, 5, 0);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(*out, Bytes("hello"));
  EXPECT_FALSE(DecompressPage(CompressionCodec::kLz4Raw, block, 6, 0).ok());
  EXPECT_FALSE(DecompressPage(CompressionCodec::kLz4Raw, block, 4, 0).ok());
}

TEST(DecompressPageTest, RejectsUnsupportedCodecs) {
  for (CompressionCodec codec :
       {CompressionCodec::kLzo, CompressionCodec::kBrotli, CompressionCodec::kLz4}) {
    absl::StatusOr<std::vector<uint8_t>> out = DecompressPage(codec, Bytes("x"), 1, 0);
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(out.status().code(), absl::StatusCode::kUnimplemented);
  }
}

TEST(DecompressPageTest, RefusesHugeOrNegativeSizesBeforeAllocating) {
  EXPECT_FALSE(
      DecompressPage(CompressionCodec::kZstd, Bytes("x"), kMaxUncompressedPageSize + 1, 0).ok());
  EXPECT_FALSE(DecompressPage(CompressionCodec::kSnappy, Bytes("x"), -1, 0).ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
