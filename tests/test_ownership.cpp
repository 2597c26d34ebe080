// The one ownership rule (tlm/ownership.h), as the RTL's ray issuer applies it: Cube-4
// interleaving of footprint base columns, clamped inside the volume, continued outside it.
#include <gtest/gtest.h>

#include "tlm/ownership.h"

namespace erp::tlm_model {
namespace {

constexpr int kWeightBits = 8;

hw::AxisPosition at(double column, bool in_volume) {
  return {static_cast<std::int32_t>(column * (1 << kWeightBits)), in_volume};
}

TEST(Ownership, ColumnXIsOwnedByPeXModP) {
  for (int pes : {1, 2, 3, 4, 8, 24}) {
    for (int x = 0; x < 63; ++x) {
      EXPECT_EQ(owning_pe(at(x, true), 64, pes, kWeightBits), x % pes) << x << " P " << pes;
      EXPECT_EQ(owning_pe(at(x + 0.75, true), 64, pes, kWeightBits), x % pes) << x;
    }
  }
}

TEST(Ownership, TheLastColumnInsideTheVolumeSharesTheFootprintOfTheOneBefore) {
  // A footprint spans columns base and base + 1: the last column's rays sample at nx - 2.
  EXPECT_EQ(owning_pe(at(63, true), 64, 3, kWeightBits), 62 % 3);
  EXPECT_EQ(owning_pe(at(63, false), 64, 3, kWeightBits), 63 % 3);
}

TEST(Ownership, OutsideTheVolumeTheInterleaveContinues) {
  EXPECT_EQ(owning_pe(at(-1, false), 64, 3, kWeightBits), 2);
  EXPECT_EQ(owning_pe(at(-0.25, false), 64, 3, kWeightBits), 2);  // floor, not truncation
  EXPECT_EQ(owning_pe(at(-3, false), 64, 3, kWeightBits), 0);
  EXPECT_EQ(owning_pe(at(-4, false), 64, 3, kWeightBits), 2);
  EXPECT_EQ(owning_pe(at(65, false), 64, 3, kWeightBits), 65 % 3);
  EXPECT_EQ(owning_pe(at(70, false), 64, 4, kWeightBits), 70 % 4);
}

}  // namespace
}  // namespace erp::tlm_model
