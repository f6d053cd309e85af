// The Parquet format's enumerations (values as in the Apache parquet.thrift specification) and
// their specification names.
//
// Values are stored as read from the file; an enumerator outside the known range is kept as is, so
// that metadata of newer writers still parses and later stages can reject what they do not support.
// The *Name functions return the spec's upper-case name, or "UNKNOWN(<value>)".
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_TYPES_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_TYPES_H_

#include <cstdint>
#include <string>

namespace trajbench::argoverse2 {

enum class PhysicalType : int32_t {
  kBoolean = 0,
  kInt32 = 1,
  kInt64 = 2,
  kInt96 = 3,
  kFloat = 4,
  kDouble = 5,
  kByteArray = 6,
  kFixedLenByteArray = 7,
};

enum class Repetition : int32_t { kRequired = 0, kOptional = 1, kRepeated = 2 };

enum class ConvertedType : int32_t {
  kUtf8 = 0,
  kMap = 1,
  kMapKeyValue = 2,
  kList = 3,
  kEnum = 4,
  kDecimal = 5,
  kDate = 6,
  kTimeMillis = 7,
  kTimeMicros = 8,
  kTimestampMillis = 9,
  kTimestampMicros = 10,
  kUint8 = 11,
  kUint16 = 12,
  kUint32 = 13,
  kUint64 = 14,
  kInt8 = 15,
  kInt16 = 16,
  kInt32 = 17,
  kInt64 = 18,
  kJson = 19,
  kBson = 20,
  kInterval = 21,
};

enum class Encoding : int32_t {
  kPlain = 0,
  kPlainDictionary = 2,
  kRle = 3,
  kBitPacked = 4,
  kDeltaBinaryPacked = 5,
  kDeltaLengthByteArray = 6,
  kDeltaByteArray = 7,
  kRleDictionary = 8,
  kByteStreamSplit = 9,
};

enum class CompressionCodec : int32_t {
  kUncompressed = 0,
  kSnappy = 1,
  kGzip = 2,
  kLzo = 3,
  kBrotli = 4,
  kLz4 = 5,
  kZstd = 6,
  kLz4Raw = 7,
};

enum class PageType : int32_t {
  kDataPage = 0,
  kIndexPage = 1,
  kDictionaryPage = 2,
  kDataPageV2 = 3,
};

// The member of the LogicalType union (its thrift field id).
enum class LogicalTypeKind : int16_t {
  kString = 1,
  kMap = 2,
  kList = 3,
  kEnum = 4,
  kDecimal = 5,
  kDate = 6,
  kTime = 7,
  kTimestamp = 8,
  kInteger = 10,
  kUnknown = 11,
  kJson = 12,
  kBson = 13,
  kUuid = 14,
  kFloat16 = 15,
};

std::string PhysicalTypeName(PhysicalType type);
std::string RepetitionName(Repetition repetition);
std::string ConvertedTypeName(ConvertedType type);
std::string EncodingName(Encoding encoding);
std::string CompressionCodecName(CompressionCodec codec);
std::string PageTypeName(PageType type);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_TYPES_H_
