#include "thermal_slam/thermal/thermal_state_packing.h"

#include <cstring>
#include <limits>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

uint32_t Bits(const float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

TEST(ThermalStatePackingTest, BytePlanesOfTheBitPatterns) {
  // 1.f is 0x3f800000, 2.f is 0x40000000.
  const std::string bytes = PackFloatColumn({1.f, 2.f}, 0);
  EXPECT_EQ(bytes, std::string("\x00\x00\x00\x00\x80\x00\x3f\x40", 8));
  // Delta-coded once: 2.f - 1.f in bits is 0x00800000.
  EXPECT_EQ(PackFloatColumn({1.f, 2.f}, 1),
            std::string("\x00\x00\x00\x00\x80\x80\x3f\x00", 8));
}

TEST(ThermalStatePackingTest, EveryBitPatternAndOrderRoundTrips) {
  const std::vector<float> values = {0.f,
                                     -0.f,
                                     1.5f,
                                     -3.25e-20f,
                                     std::numeric_limits<float>::infinity(),
                                     std::numeric_limits<float>::quiet_NaN(),
                                     std::numeric_limits<float>::denorm_min(),
                                     std::numeric_limits<float>::max(),
                                     7.f};
  for (int order = 0; order <= 3; ++order) {
    const std::string bytes = PackFloatColumn(values, order);
    ASSERT_EQ(bytes.size(), 4 * values.size());
    const auto back =
        UnpackFloatColumn(bytes, values.size(), order, "test", "c");
    ASSERT_TRUE(back.ok()) << back.status();
    ASSERT_EQ(back->size(), values.size());
    for (size_t i = 0; i < values.size(); ++i) {
      EXPECT_EQ(Bits((*back)[i]), Bits(values[i])) << order << " " << i;
    }
  }
  EXPECT_TRUE(PackFloatColumn({}, 2).empty());
  EXPECT_TRUE(UnpackFloatColumn("", 0, 2, "test", "c")->empty());
}

TEST(ThermalStatePackingTest, WrongSizeIsNamed) {
  const auto back = UnpackFloatColumn(std::string(7, '\0'), 2, 0,
                                      "thermal cloud of node (0, 1)", "range");
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.status().message(),
            "thermal cloud of node (0, 1): column range has 7 bytes, expected "
            "4 * 2");
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
