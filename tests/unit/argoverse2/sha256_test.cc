#include "datasets/argoverse2/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace trajbench::argoverse2 {
namespace {

// Check values from FIPS 180-2, appendix B (and the well-known digest of the empty string).
TEST(Sha256HexTest, HashesTheOneBlockMessageAbc) {
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256HexTest, HashesTheEmptyString) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256HexTest, HashesTheTwoBlockMessage) {
  const std::string message = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  ASSERT_EQ(message.size(), 56u);
  EXPECT_EQ(Sha256Hex(message), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

// FIPS 180-2 B.3: one million repetitions of 'a' (many full blocks, a one-block tail).
TEST(Sha256HexTest, HashesOneMillionAs) {
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// The streaming hasher gives the FIPS 180-2 digests above for every way of cutting the message:
// pieces of 1, 7, 63, 64 and 65 bytes cross the 64-byte block boundary at every offset.
TEST(Sha256HasherTest, AnySplitOfTheMessageGivesTheOneShotDigest) {
  const std::string two_blocks = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  const std::string million(1000000, 'a');
  for (const size_t piece : {size_t{1}, size_t{7}, size_t{63}, size_t{64}, size_t{65}}) {
    Sha256Hasher hasher;
    for (size_t at = 0; at < two_blocks.size(); at += piece) {
      hasher.Update(std::string_view(two_blocks).substr(at, piece));
    }
    EXPECT_EQ(hasher.FinishHex(),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1")
        << "pieces of " << piece;
    for (size_t at = 0; at < million.size(); at += piece) {
      hasher.Update(std::string_view(million).substr(at, piece));
    }
    EXPECT_EQ(hasher.FinishHex(),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0")
        << "pieces of " << piece;
  }
}

// FinishHex starts a new message: a second digest without input is the empty string's; empty
// updates change nothing.
TEST(Sha256HasherTest, FinishStartsANewMessage) {
  Sha256Hasher hasher;
  hasher.Update("");
  hasher.Update("abc");
  hasher.Update("");
  EXPECT_EQ(hasher.FinishHex(), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hasher.FinishHex(), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

}  // namespace
}  // namespace trajbench::argoverse2
