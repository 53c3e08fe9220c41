// The run loops' report of bursts of wear (evolution/src/RunSupport.h): the warning's text, the
// count, and the source asked for only where there is a burst.

#include <gtest/gtest.h>

#include <string>

#include "RunSupport.h"

using namespace railwear;

TEST(BurstReport, WarnsInTheLogWithTheRunThatBookedMost) {
    detail::BurstReport report("step", "steps", true);
    std::string log;
    int asked = 0;
    const auto source = [&] {
        ++asked;
        return std::string("Curve R650 at 80 km/h");
    };
    for (int step = 1; step <= 5; ++step) report.next(step, 0.5e-6, source, log);
    EXPECT_TRUE(log.empty());
    report.next(6, 2.0e-3, source, log);
    EXPECT_EQ(log,
              "warning: step 6 wore 2.0000 mm deep, 4000 times the median of the steps before (0.0005 mm), most of "
              "it from Curve R650 at 80 km/h: check that run (a wheelset chattering or sliding where its contact "
              "jumps)\n");
    EXPECT_EQ(report.count(), 1);
    EXPECT_EQ(asked, 1);
}
