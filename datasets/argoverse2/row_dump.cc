#include "datasets/argoverse2/row_dump.h"

#include <charconv>
#include <cstdint>
#include <system_error>
#include <type_traits>

namespace trajbench::argoverse2 {
namespace {

void AppendNumber(std::string& out, double value) {
  char buffer[64];
  const std::to_chars_result result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 17);
  out.append(buffer, result.ptr);
}

template <typename Integer>
void AppendInteger(std::string& out, Integer value) {
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void AppendEscaped(std::string& out, const std::string& value) {
  for (const char c : value) {
    switch (c) {
      case '\\':
        out.append("\\\\");
        break;
      case '\t':
        out.append("\\t");
        break;
      case '\n':
        out.append("\\n");
        break;
      case '\r':
        out.append("\\r");
        break;
      default:
        out.push_back(c);
    }
  }
}

// Writes slot `slot` of `column` (not null).
template <typename T>
void AppendValue(std::string& out, const ParquetColumn& column, const std::vector<T>& values,
                 size_t slot) {
  if constexpr (std::is_same_v<T, bool>) {
    out.append(values[slot] ? "true" : "false");
  } else if constexpr (std::is_same_v<T, int64_t>) {
    if (column.converted_type == ConvertedType::kUint64) {
      AppendInteger(out, static_cast<uint64_t>(values[slot]));
    } else {
      AppendInteger(out, values[slot]);
    }
  } else if constexpr (std::is_same_v<T, int32_t>) {
    if (column.converted_type == ConvertedType::kUint32) {
      AppendInteger(out, static_cast<uint32_t>(values[slot]));
    } else {
      AppendInteger(out, values[slot]);
    }
  } else if constexpr (std::is_same_v<T, std::string>) {
    AppendEscaped(out, values[slot]);
  } else {
    AppendNumber(out, static_cast<double>(values[slot]));
  }
}

template <typename T>
void AppendSlot(std::string& out, const ParquetColumn& column, const std::vector<T>& values,
                size_t slot) {
  if (column.is_null[slot]) {
    out.append("\\N");
  } else {
    AppendValue(out, column, values, slot);
  }
}

void AppendCell(std::string& out, const ParquetColumn& column, size_t row) {
  std::visit(
      [&](const auto& values) {
        if (!column.is_list) {
          AppendSlot(out, column, values, row);
          return;
        }
        if (column.row_is_null[row]) {
          out.append("\\N");
          return;
        }
        out.push_back('[');
        const size_t begin = static_cast<size_t>(column.list_offsets[row]);
        const size_t end = static_cast<size_t>(column.list_offsets[row + 1]);
        for (size_t slot = begin; slot < end; ++slot) {
          if (slot > begin) out.push_back(',');
          AppendSlot(out, column, values, slot);
        }
        out.push_back(']');
      },
      column.values);
}

}  // namespace

std::string CanonicalRowDump(const ParquetTable& table) {
  std::string out;
  const size_t rows = table.num_rows > 0 ? static_cast<size_t>(table.num_rows) : 0;
  out.reserve(rows * (16 * table.columns.size() + 1));
  for (size_t row = 0; row < rows; ++row) {
    for (size_t c = 0; c < table.columns.size(); ++c) {
      if (c > 0) out.push_back('\t');
      AppendCell(out, table.columns[c], row);
    }
    out.push_back('\n');
  }
  return out;
}

}  // namespace trajbench::argoverse2
