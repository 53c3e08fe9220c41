#pragma once
// The layout of wheel-wear and rail-wear results directories, shared by the runs that write them
// and the reports that read them (internal header; the public descriptions are in
// WheelWearEvolution.h and RailWearEvolution.h).

#include <cstdio>
#include <filesystem>
#include <string>

namespace railwear::detail {

inline constexpr const char* kParametersFile = "control-parameters.csv";
inline constexpr const char* kParametersHeader =
    "step,mileage_km,wheelset,side,Sd_mm,Sh_mm,qR_mm,Tw_mm,St_mm,dSd_mm,dSt_mm\n";

inline const char* sideName(int side) { return side == 0 ? "left" : "right"; }

/// "step-NNNNNN".
inline std::string stepName(int step) {
    char b[32];
    std::snprintf(b, sizeof b, "step-%06d", step);
    return b;
}

/// "wsK-left" for wheelset K (1-based) and side.
inline std::string wheelName(int wheelset, int side) { return "ws" + std::to_string(wheelset) + "-" + sideName(side); }

/// DIR/profiles/step-NNNNNN/wsK-side.prf
inline std::filesystem::path profileFile(const std::filesystem::path& dir, int step, int wheelset, int side) {
    return dir / "profiles" / stepName(step) / (wheelName(wheelset, side) + ".prf");
}

/// DIR/wear-depth/step-NNNNNN.csv
inline std::filesystem::path depthFile(const std::filesystem::path& dir, int step) {
    return dir / "wear-depth" / (stepName(step) + ".csv");
}

inline constexpr const char* kRailParametersFile = "rail-control-parameters.csv";
inline constexpr const char* kRailParametersHeader = "iteration,tonnage_Mt,rail,W1_mm,W2_mm,W3_mm,W4_mm\n";

/// "iteration-NNNNNN".
inline std::string iterationName(int iteration) {
    char b[32];
    std::snprintf(b, sizeof b, "iteration-%06d", iteration);
    return b;
}

/// DIR/profiles/iteration-NNNNNN/side.prf
inline std::filesystem::path railProfileFile(const std::filesystem::path& dir, int iteration, int side) {
    return dir / "profiles" / iterationName(iteration) / (std::string(sideName(side)) + ".prf");
}

/// DIR/wear-depth/iteration-NNNNNN.csv
inline std::filesystem::path railDepthFile(const std::filesystem::path& dir, int iteration) {
    return dir / "wear-depth" / (iterationName(iteration) + ".csv");
}

}  // namespace railwear::detail
