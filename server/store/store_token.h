// Bearer tokens of the store: the text handed to a user once, and the SHA-256 kept instead.
//
// NewTokenText: "tb_" + 64 lower-case hex digits of 32 bytes from getrandom(2) (Internal when the
// system's random source fails). TokenHash: the SHA-256 of the whole text, 64 hex digits.
#ifndef TRAJBENCH_SERVER_STORE_STORE_TOKEN_H_
#define TRAJBENCH_SERVER_STORE_STORE_TOKEN_H_

#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace trajbench::store {

absl::StatusOr<std::string> NewTokenText();
std::string TokenHash(std::string_view token);

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_STORE_TOKEN_H_
