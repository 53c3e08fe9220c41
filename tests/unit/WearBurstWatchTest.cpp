// The watch on the wear steps' largest depths: recorded sequences from the wheel-wear sample.

#include <gtest/gtest.h>

#include <vector>

#include "railwear/wear/WearBurstWatch.h"

using namespace railwear;

namespace {

struct Flag {
    int step;
    double ratio;
};

// The steps the watch flags among `depths` [mm], numbered from `first`.
std::vector<Flag> flagged(const std::vector<double>& depths, int first) {
    WearBurstWatch watch;
    std::vector<Flag> out;
    for (std::size_t k = 0; k < depths.size(); ++k)
        if (const auto b = watch.next(depths[k] * 1e-3)) out.push_back({first + static_cast<int>(k), b->ratio});
    return out;
}

}  // namespace

TEST(WearBurstWatch, FlagsTheBurstOfTheDenseTablesFullRun) {
    // The sample's full run with contact tables every 0.05 mm, steps 4860-4899 (run.log): a
    // steady 0.5-0.6 µm, then wheelsets 2 and 3 wore their upper flank in bursts up to 2 mm deep
    // in one 10 km step. Flagged: the steps over 20 times the median of the 20 before.
    const std::vector<double> depths{
        0.0006, 0.0006, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005,
        0.0005, 0.0006, 0.0006, 0.0006, 0.0006, 0.0006, 0.0006, 0.0014, 0.0020, 0.0032,
        0.0047, 0.0115, 0.0114, 0.0263, 0.0100, 0.0122, 0.0128, 0.0061, 0.0166, 0.0233,
        0.0123, 0.0077, 2.0135, 0.0009, 0.0009, 0.0010, 0.0010, 0.0009, 0.0009, 0.0010};
    const std::vector<Flag> f = flagged(depths, 4860);
    ASSERT_EQ(f.size(), 4u);
    EXPECT_EQ(f[0].step, 4883);
    EXPECT_NEAR(f[0].ratio, 0.0263 / 0.0006, 1e-9);  // 43.8: the median is 0.6 µm
    EXPECT_EQ(f[1].step, 4885);
    EXPECT_EQ(f[2].step, 4886);
    EXPECT_EQ(f[3].step, 4892);
    EXPECT_NEAR(f[3].ratio, 2.0135 / 0.0077, 1e-9);  // the bursts before have raised the median
}

TEST(WearBurstWatch, LeavesTheUnevenWearOfACurveAlone) {
    // R350 alone at weight 1 (steps 970-1000 of a 1000-step run, 0.1 mm tables): flange contact
    // comes and goes, one step 15 times the median. None flagged; nor a step among the first five.
    EXPECT_TRUE(flagged({0.0037, 0.0011, 0.0043, 0.0007, 0.0006, 0.0007, 0.0007, 0.0017, 0.0026, 0.0010, 0.0010,
                         0.0010, 0.0008, 0.0008, 0.0007, 0.0007, 0.0006, 0.0006, 0.0006, 0.0005, 0.0006, 0.0005,
                         0.0006, 0.0006, 0.0007, 0.0019, 0.0018, 0.0014, 0.0103, 0.0008, 0.0014},
                        970)
                    .empty());
    EXPECT_TRUE(flagged({0.0001, 0.0001, 0.0001, 0.0001, 0.1}, 1).empty());
    ASSERT_EQ(flagged({0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.1}, 1).size(), 1u);
}

TEST(WearBurstWatch, AStepShallowerThanTheFloorIsNoBurst) {
    // After steps without wear, a 0.5 µm step is not a burst (the floor is 1 µm); 2 µm is.
    EXPECT_TRUE(flagged({0, 0, 0, 0, 0, 0.0005}, 1).empty());
    const std::vector<Flag> f = flagged({0, 0, 0, 0, 0, 0.002}, 1);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].step, 6);
}
