#include "datasets/argoverse2/page_decompression.h"

#include <lz4.h>
#include <snappy.h>
#include <zlib.h>
#include <zstd.h>

#include <limits>
#include <string>

#include "absl/strings/str_cat.h"

namespace trajbench::argoverse2 {
namespace {

absl::Status CodecError(CompressionCodec codec, uint64_t offset, const std::string& what) {
  return absl::DataLossError(
      absl::StrCat("offset ", offset, ": ", CompressionCodecName(codec), " page: ", what));
}

absl::Status DecompressSnappy(std::span<const uint8_t> in, std::vector<uint8_t>& out,
                              uint64_t offset) {
  const char* src = reinterpret_cast<const char*>(in.data());
  size_t declared = 0;
  if (!snappy::GetUncompressedLength(src, in.size(), &declared)) {
    return CodecError(CompressionCodec::kSnappy, offset, "invalid length preamble");
  }
  if (declared != out.size()) {
    return CodecError(
        CompressionCodec::kSnappy, offset,
        absl::StrCat("preamble says ", declared, " bytes, page header says ", out.size()));
  }
  if (!snappy::RawUncompress(src, in.size(), reinterpret_cast<char*>(out.data()))) {
    return CodecError(CompressionCodec::kSnappy, offset, "invalid stream");
  }
  return absl::OkStatus();
}

absl::Status DecompressGzip(std::span<const uint8_t> in, std::vector<uint8_t>& out,
                            uint64_t offset) {
  if (in.size() > std::numeric_limits<uInt>::max() ||
      out.size() > std::numeric_limits<uInt>::max()) {
    return CodecError(CompressionCodec::kGzip, offset, "page too large for zlib");
  }
  z_stream stream{};
  // 15 + 32: a zlib or gzip header, detected automatically.
  if (inflateInit2(&stream, 15 + 32) != Z_OK) {
    return CodecError(CompressionCodec::kGzip, offset, "inflateInit2 failed");
  }
  stream.next_in = const_cast<Bytef*>(in.data());
  stream.avail_in = static_cast<uInt>(in.size());
  stream.next_out = out.data();
  stream.avail_out = static_cast<uInt>(out.size());
  // A stream longer than the output cannot reach Z_STREAM_END.
  const int result = inflate(&stream, Z_FINISH);
  const size_t produced = out.size() - stream.avail_out;
  inflateEnd(&stream);
  if (result != Z_STREAM_END) {
    return CodecError(
        CompressionCodec::kGzip, offset,
        absl::StrCat("inflate did not end within ", out.size(), " bytes (zlib code ", result, ")"));
  }
  if (produced != out.size()) {
    return CodecError(
        CompressionCodec::kGzip, offset,
        absl::StrCat("decodes to ", produced, " bytes, page header says ", out.size()));
  }
  return absl::OkStatus();
}

absl::Status DecompressZstd(std::span<const uint8_t> in, std::vector<uint8_t>& out,
                            uint64_t offset) {
  const unsigned long long frame_size = ZSTD_getFrameContentSize(in.data(), in.size());
  if (frame_size == ZSTD_CONTENTSIZE_ERROR) {
    return CodecError(CompressionCodec::kZstd, offset, "invalid frame header");
  }
  if (frame_size != ZSTD_CONTENTSIZE_UNKNOWN && frame_size != out.size()) {
    return CodecError(
        CompressionCodec::kZstd, offset,
        absl::StrCat("frame says ", frame_size, " bytes, page header says ", out.size()));
  }
  const size_t produced = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(produced)) {
    return CodecError(CompressionCodec::kZstd, offset, ZSTD_getErrorName(produced));
  }
  if (produced != out.size()) {
    return CodecError(
        CompressionCodec::kZstd, offset,
        absl::StrCat("decodes to ", produced, " bytes, page header says ", out.size()));
  }
  return absl::OkStatus();
}

absl::Status DecompressLz4Raw(std::span<const uint8_t> in, std::vector<uint8_t>& out,
                              uint64_t offset) {
  constexpr size_t kIntMax = static_cast<size_t>(std::numeric_limits<int>::max());
  if (in.size() > kIntMax || out.size() > kIntMax) {
    return CodecError(CompressionCodec::kLz4Raw, offset, "page too large for lz4");
  }
  const int produced = LZ4_decompress_safe(
      reinterpret_cast<const char*>(in.data()), reinterpret_cast<char*>(out.data()),
      static_cast<int>(in.size()), static_cast<int>(out.size()));
  if (produced < 0) return CodecError(CompressionCodec::kLz4Raw, offset, "invalid block");
  if (static_cast<size_t>(produced) != out.size()) {
    return CodecError(
        CompressionCodec::kLz4Raw, offset,
        absl::StrCat("decodes to ", produced, " bytes, page header says ", out.size()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<uint8_t>> DecompressPage(CompressionCodec codec,
                                                    std::span<const uint8_t> compressed,
                                                    int64_t uncompressed_size, uint64_t offset) {
  if (uncompressed_size < 0 || uncompressed_size > kMaxUncompressedPageSize) {
    return CodecError(codec, offset,
                      absl::StrCat("uncompressed size ", uncompressed_size, " outside 0..",
                                   kMaxUncompressedPageSize));
  }
  const size_t size = static_cast<size_t>(uncompressed_size);
  if (codec == CompressionCodec::kUncompressed) {
    if (compressed.size() != size) {
      return CodecError(codec, offset,
                        absl::StrCat(compressed.size(), " stored bytes, page header says ", size));
    }
    return std::vector<uint8_t>(compressed.begin(), compressed.end());
  }
  std::vector<uint8_t> out(size);
  absl::Status status;
  switch (codec) {
    case CompressionCodec::kSnappy:
      status = DecompressSnappy(compressed, out, offset);
      break;
    case CompressionCodec::kGzip:
      status = DecompressGzip(compressed, out, offset);
      break;
    case CompressionCodec::kZstd:
      status = DecompressZstd(compressed, out, offset);
      break;
    case CompressionCodec::kLz4Raw:
      status = DecompressLz4Raw(compressed, out, offset);
      break;
    default:
      return absl::UnimplementedError(
          absl::StrCat("offset ", offset, ": unsupported codec ", CompressionCodecName(codec)));
  }
  if (!status.ok()) return status;
  return out;
}

}  // namespace trajbench::argoverse2
