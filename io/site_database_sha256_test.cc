#include "io/site_database_sha256.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

// FIPS 180-4 / NIST CSRC example values.
TEST(Sha256Test, MatchesTheStandardVectors) {
  EXPECT_EQ(Sha256Hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(
      Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
      "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, IncrementalEqualsOneShot) {
  const std::string text(1000, 'x');
  Sha256 hash;
  for (size_t i = 0; i < text.size(); i += 7) {
    hash.Update(text.data() + i, std::min<size_t>(7, text.size() - i));
  }
  const auto digest = hash.Finish();
  char hex[65];
  for (int i = 0; i < 32; ++i) snprintf(hex + 2 * i, 3, "%02x", digest[i]);
  EXPECT_EQ(std::string(hex), Sha256Hex(text));
}

TEST(Sha256Test, NamesAMissingFile) {
  const auto hex = Sha256HexOfFile("/nonexistent/state.pbstream");
  ASSERT_FALSE(hex.ok());
  EXPECT_NE(hex.status().message().find("/nonexistent/state.pbstream"),
            std::string::npos);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
