#include "datasets/cache/column_codec.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "absl/strings/str_cat.h"

namespace trajbench::cache {
namespace {

enum class ColumnKind : uint8_t {
  kDecimal = 0,
  kFloat32 = 1,
  kFloat64 = 2,
};

constexpr int kMaxDecimals = 6;
constexpr int kMillimetreDecimals = 3;
constexpr int kMaxDeltaOrder = 2;
constexpr std::array<double, kMaxDecimals + 1> kPowersOfTen = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
// Integers below this magnitude are exact in a double.
constexpr double kExactIntegerLimit = 9007199254740992.0;  // 2^53

// The fixed-point integer of `value` with `decimals` decimals, when it exists.
bool ToDecimal(double value, int decimals, int64_t* fixed) {
  const double scaled = value * kPowersOfTen[decimals];
  if (!std::isfinite(scaled) || std::fabs(scaled) >= kExactIntegerLimit) return false;
  *fixed = std::llround(scaled);
  return true;
}

double FromDecimal(int64_t fixed, int decimals) {
  return static_cast<double>(fixed) / kPowersOfTen[decimals];
}

bool IsExactDecimal(double value, int decimals) {
  int64_t fixed = 0;
  return ToDecimal(value, decimals, &fixed) &&
         std::bit_cast<uint64_t>(FromDecimal(fixed, decimals)) == std::bit_cast<uint64_t>(value);
}

bool IsExactFloat32(double value) {
  return std::bit_cast<uint64_t>(static_cast<double>(static_cast<float>(value))) ==
         std::bit_cast<uint64_t>(value);
}

// Sign-magnitude IEEE bits to an integer of the same order (-0.0 just below +0.0).
uint64_t OrderedFromBits(uint64_t bits, int width) {
  const uint64_t sign = uint64_t{1} << (width - 1);
  if ((bits & sign) == 0) return bits;
  return ~(bits & (sign - 1));
}

uint64_t BitsFromOrdered(uint64_t ordered, int width) {
  const uint64_t sign = uint64_t{1} << (width - 1);
  const uint64_t mask = width == 64 ? ~uint64_t{0} : (uint64_t{1} << width) - 1;
  if (static_cast<int64_t>(ordered) >= 0) return ordered & mask;
  return ((~ordered) & (sign - 1)) | sign;
}

uint64_t ZigZag(uint64_t value) {
  return (value << 1) ^ (static_cast<int64_t>(value) < 0 ? ~uint64_t{0} : uint64_t{0});
}

uint64_t UnZigZag(uint64_t value) { return (value >> 1) ^ (~(value & 1) + 1); }

int VarintSize(uint64_t value) {
  int size = 1;
  while (value >= 0x80) {
    value >>= 7;
    ++size;
  }
  return size;
}

// Delta of the given order in wrap-around arithmetic; the first `order` values stay as they are
// relative to zero history.
std::vector<uint64_t> Delta(const std::vector<uint64_t>& values, int order) {
  std::vector<uint64_t> out = values;
  for (int pass = 0; pass < order; ++pass) {
    for (size_t i = out.size(); i-- > 1;) out[i] -= out[i - 1];
  }
  return out;
}

// The kind and decimals for `values`.
std::pair<ColumnKind, int> ChooseKind(std::span<const double> values, ColumnPrecision precision) {
  for (int decimals = 0; decimals <= kMaxDecimals; ++decimals) {
    bool exact = true;
    for (double v : values) {
      if (!IsExactDecimal(v, decimals)) {
        exact = false;
        break;
      }
    }
    if (exact) return {ColumnKind::kDecimal, decimals};
    if (precision == ColumnPrecision::kMillimetre && decimals == kMillimetreDecimals) {
      bool representable = true;
      int64_t fixed = 0;
      for (double v : values) {
        if (!ToDecimal(v, decimals, &fixed)) {
          representable = false;
          break;
        }
      }
      if (representable) return {ColumnKind::kDecimal, decimals};
    }
  }
  for (double v : values) {
    if (!IsExactFloat32(v)) return {ColumnKind::kFloat64, 0};
  }
  return {ColumnKind::kFloat32, 0};
}

}  // namespace

void EncodeColumn(std::span<const double> values, ColumnPrecision precision, WireWriter& out) {
  const auto [kind, decimals] = ChooseKind(values, precision);
  std::vector<uint64_t> integers(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    switch (kind) {
      case ColumnKind::kDecimal: {
        int64_t fixed = 0;
        ToDecimal(values[i], decimals, &fixed);
        integers[i] = static_cast<uint64_t>(fixed);
        break;
      }
      case ColumnKind::kFloat32: {
        integers[i] = OrderedFromBits(std::bit_cast<uint32_t>(static_cast<float>(values[i])), 32);
        break;
      }
      case ColumnKind::kFloat64:
        integers[i] = OrderedFromBits(std::bit_cast<uint64_t>(values[i]), 64);
        break;
    }
  }
  int best_order = 0;
  size_t best_size = std::numeric_limits<size_t>::max();
  std::vector<uint64_t> best;
  for (int order = 0; order <= kMaxDeltaOrder; ++order) {
    std::vector<uint64_t> delta = Delta(integers, order);
    size_t size = 0;
    for (uint64_t d : delta) size += VarintSize(ZigZag(d));
    if (size < best_size) {
      best_size = size;
      best_order = order;
      best = std::move(delta);
    }
  }
  out.PutU8(static_cast<uint8_t>(kind));
  out.PutU8(static_cast<uint8_t>(decimals));
  out.PutU8(static_cast<uint8_t>(best_order));
  for (uint64_t d : best) out.PutVarint(ZigZag(d));
}

absl::StatusOr<std::vector<double>> DecodeColumn(size_t count, WireReader& in, const char* field) {
  absl::StatusOr<uint8_t> kind = in.ReadU8(field);
  if (!kind.ok()) return kind.status();
  absl::StatusOr<uint8_t> decimals = in.ReadU8(field);
  if (!decimals.ok()) return decimals.status();
  absl::StatusOr<uint8_t> order = in.ReadU8(field);
  if (!order.ok()) return order.status();
  if (*kind > static_cast<uint8_t>(ColumnKind::kFloat64)) {
    return in.Error(field, absl::StrCat("unknown column kind ", static_cast<int>(*kind)));
  }
  if (*decimals > kMaxDecimals) {
    return in.Error(field,
                    absl::StrCat("decimals ", static_cast<int>(*decimals), " > ", kMaxDecimals));
  }
  if (*order > kMaxDeltaOrder) {
    return in.Error(field,
                    absl::StrCat("delta order ", static_cast<int>(*order), " > ", kMaxDeltaOrder));
  }
  if (count > in.remaining()) {
    return in.Error(field, absl::StrCat(count, " values cannot fit in ", in.remaining(), " bytes"));
  }
  // One pass after the varints: zigzag, the running sums of the delta order, the value.
  std::vector<uint64_t> integers(count);
  if (absl::Status read = in.ReadVarints(integers, field); !read.ok()) return read;
  uint64_t first = 0;   // running sum undoing the first delta
  uint64_t second = 0;  // running sum undoing the second delta
  const int delta_order = *order;
  const int decimal_places = *decimals;
  const auto kind_of = static_cast<ColumnKind>(*kind);
  std::vector<double> values(count);
  for (size_t i = 0; i < count; ++i) {
    uint64_t integer = UnZigZag(integers[i]);
    if (delta_order >= 1) integer = first += integer;
    if (delta_order >= 2) integer = second += integer;
    switch (kind_of) {
      case ColumnKind::kDecimal:
        values[i] = FromDecimal(static_cast<int64_t>(integer), decimal_places);
        break;
      case ColumnKind::kFloat32:
        values[i] = static_cast<double>(
            std::bit_cast<float>(static_cast<uint32_t>(BitsFromOrdered(integer, 32))));
        break;
      case ColumnKind::kFloat64:
        values[i] = std::bit_cast<double>(BitsFromOrdered(integer, 64));
        break;
    }
  }
  return values;
}

}  // namespace trajbench::cache
