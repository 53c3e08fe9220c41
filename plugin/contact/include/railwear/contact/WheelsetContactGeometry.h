#pragma once
/// @file
/// Online contact search for a wheelset on a pair of rails (conventions in WheelsetGeometry.h):
/// contact points at any pose, and the rigid-contact pose (height and roll at which both wheels
/// just touch) for a given lateral displacement and yaw. This is the reference the contact
/// table is built from and compared with.

#include <optional>

#include "railwear/contact/RailSurface.h"
#include "railwear/contact/WheelSurface.h"

namespace railwear {

/// The contact locus of one wheel at one pose: per wheel sample, its position in the side
/// frame and its vertical separation from the rail (+inf where there is none).
struct WheelLocus {
    std::vector<double> x, y, z, gap;
};

/// Points of a surface in a contact frame: their coordinates η, ζ, and 1/(η[i+1] − η[i]).
struct FramedChords {
    std::vector<double> eta, zeta, perEta;
};

/// Scratch arrays of one search; one per thread, reused to avoid allocation.
struct ContactWorkspace {
    std::array<WheelLocus, 2> locus;
    std::vector<int> minima, barriers;
    std::vector<double> nodeWheel, nodeRail, nodeRadius, nodeWheelArc, nodeRailArc;
    std::vector<double> railY, railZ;  // the rail samples a separation function rasters
    FramedChords wheelChords, railChords;
};

class WheelsetContactGeometry {
public:
    struct Options {
        double wheelSampleSpacing = 0.2e-3;  ///< wheel profile sampling for the search [m]
        double candidateGapLimit = 1.0e-3;   ///< keep minima up to this far above the lowest [m]
        /// Neighbouring minima whose barrier rises less than this are one contact point: it
        /// keeps measured-profile ripple from splitting a patch [m].
        double candidateMergeBarrier = 10e-6;
        double separationStep = 0.1e-3;      ///< η step of separation functions [m]
        double separationMax = 1.0e-3;       ///< separation functions end where h exceeds this [m]
        int separationMaxNodes = 800;
        bool operator==(const Options& o) const {
            return wheelSampleSpacing == o.wheelSampleSpacing && candidateGapLimit == o.candidateGapLimit &&
                   candidateMergeBarrier == o.candidateMergeBarrier && separationStep == o.separationStep &&
                   separationMax == o.separationMax && separationMaxNodes == o.separationMaxNodes;
        }
    };

    /// Mountings are computed from these (new) profiles and kept when profiles are replaced.
    WheelsetContactGeometry(const Profile& leftWheel, const Profile& rightWheel,
                            const Profile& leftRail, const Profile& rightRail,
                            const WheelsetDimensions& dimensions, const TrackGauge& gauge,
                            const Options& options);
    WheelsetContactGeometry(const Profile& leftWheel, const Profile& rightWheel,
                            const Profile& leftRail, const Profile& rightRail,
                            const WheelsetDimensions& dimensions, const TrackGauge& gauge)
        : WheelsetContactGeometry(leftWheel, rightWheel, leftRail, rightRail, dimensions, gauge,
                                  Options{}) {}

    /// Replaces a worn profile; its mounting stays that of the new profile.
    void setWheelProfile(Side side, const Profile& profile);
    void setRailProfile(Side side, const Profile& profile);

    const WheelSurface& wheel(Side s) const { return wheels_[static_cast<int>(s)]; }
    const RailSurface& rail(Side s) const { return rails_[static_cast<int>(s)]; }
    const WheelsetDimensions& dimensions() const { return dimensions_; }
    const TrackGauge& gauge() const { return gauge_; }
    const Options& options() const { return options_; }

    /// Whether `other` differs from this geometry at most in its wheel profiles: the same rails
    /// and rail mountings, wheels mounted alike, the same dimensions, gauge and options. Its
    /// wheels and what is built from them (a contact table) then stand for this one's.
    bool sharesRailsWith(const WheelsetContactGeometry& other) const;

    /// Contact points (gap < 0 means interpenetration) of both wheels at `pose`.
    void evaluate(const WheelsetPose& pose, WheelsetContact& out, ContactWorkspace& ws) const;

    /// The rigid-contact pose for lateral displacement y and yaw: the height, and the roll
    /// unless prescribed, at which both wheels touch (with a prescribed roll, the lower wheel).
    /// The search starts from `rollGuess` (e.g. the solution at a neighbouring y).
    /// @throws Error if no contact is found (e.g. the wheel is off the rail).
    WheelsetPose solveRigid(double y, double yaw, std::optional<double> roll,
                            ContactWorkspace& ws, double rollGuess = 0.0) const;

    /// Makes `out` able to hold every separation function of one evaluation.
    void prepare(WheelsetContact& out) const;

private:
    std::array<WheelSurface, 2> wheels_;
    std::array<RailSurface, 2> rails_;
    WheelsetDimensions dimensions_;
    TrackGauge gauge_;
    Options options_;
};

}  // namespace railwear
