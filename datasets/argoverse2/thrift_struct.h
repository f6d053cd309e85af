// Building blocks for hand-written readers of Thrift structs on top of CompactDecoder.
//
// ReadThriftStruct runs the field loop of one struct and hands each field header to a callback,
// which reads the value (after CheckFieldType) or skips it. ReadThriftList reads a list whose
// elements must all have one type. WithContext prefixes a failed status with where it happened
// ("ColumnMetaData.codec"), so that nested readers produce a path to the failing field.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_STRUCT_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_STRUCT_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/thrift_compact.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {

// `status` unchanged when ok, else the same code with "<context>: " before the message.
absl::Status WithContext(const absl::Status& status, const std::string& context);

// Fails unless `field` has type `expected`; either boolean type matches a boolean expectation.
absl::Status CheckFieldType(const FieldHeader& field, CompactType expected, uint64_t offset,
                            const std::string& context);

// Fails naming `context` unless every bit of `required` is set in `seen` (bit i = field id i).
absl::Status CheckRequiredFields(uint64_t seen, uint64_t required, uint64_t offset,
                                 const std::string& context);

// on_field: absl::Status(const FieldHeader&), called for every field before the stop byte.
template <typename OnField>
absl::Status ReadThriftStruct(CompactDecoder& decoder, OnField&& on_field) {
  TRAJBENCH_RETURN_IF_ERROR(decoder.BeginStruct());
  while (true) {
    TRAJBENCH_ASSIGN_OR_RETURN(const FieldHeader field, decoder.ReadFieldHeader());
    if (field.type == CompactType::kStop) break;
    TRAJBENCH_RETURN_IF_ERROR(on_field(field));
  }
  return decoder.EndStruct();
}

// read_element: absl::StatusOr<T>(CompactDecoder&). Elements are appended as they are decoded,
// never pre-allocated from the declared size.
template <typename T, typename ReadElement>
absl::StatusOr<std::vector<T>> ReadThriftList(CompactDecoder& decoder, CompactType element_type,
                                              const std::string& context,
                                              ReadElement&& read_element) {
  const uint64_t at = decoder.offset();
  absl::StatusOr<ListHeader> header = decoder.ReadListHeader();
  if (!header.ok()) return WithContext(header.status(), context);
  if (header->size > 0 && header->element_type != element_type) {
    return absl::DataLossError(absl::StrCat(context, ": offset ", at, ": list element type ",
                                            static_cast<int>(header->element_type), ", expected ",
                                            static_cast<int>(element_type)));
  }
  std::vector<T> elements;
  for (uint32_t i = 0; i < header->size; ++i) {
    absl::StatusOr<T> element = read_element(decoder);
    if (!element.ok()) return WithContext(element.status(), absl::StrCat(context, "[", i, "]"));
    elements.push_back(*std::move(element));
  }
  return elements;
}

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_STRUCT_H_
