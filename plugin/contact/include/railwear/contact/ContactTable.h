#pragma once
/// @file
/// Contact table: the rigid-contact geometry of a wheelset (WheelsetContactGeometry) computed
/// once over a grid of lateral displacements y and yaw angles, so that a dynamics step looks
/// contact data up instead of searching. It depends only on the profiles and is rebuilt when
/// one of them changes (every wear step).
///
/// A rebuild recomputes at once the yaw rows that look-ups needed since the previous one (a
/// wheelset on tangent track keeps within the first two); the others are recomputed when a
/// look-up first needs them (prepare()). A row's content depends only on the profiles, not on
/// when or by which thread it is built.
///
/// Lookup interpolates linearly in y and in yaw² (the cross-section geometry is even in yaw;
/// the longitudinal contact position is odd and changes sign with it). Contact points of
/// neighbouring nodes are matched by their position on the rail; separation functions are
/// blended without copying, aligned on the rail arc coordinate.
///
/// A dynamic pose differs from a nearby rigid one by small changes of lateral position Δy,
/// height Δz and roll Δφ. penetration() carries them to first order: the wheel point at η moves
/// by Δy, by Δφ about the axle and by Δz, so the normal interpenetration is linear in η (see
/// Interpenetration). A roll Δφ moves the wheel's tread across its rail by about r·Δφ, and the
/// contact geometry is far from linear over that distance once Δφ reaches a milliradian (a rail
/// that rolls on its own, inertial rails): lookupAligned() takes the rigid state whose wheel lies
/// across the rail where the rolled wheel does, so that first order is left mainly the tilt and
/// the height (and a lateral rest of about (r_contact − r)·Δφ).

#include <atomic>
#include <mutex>
#include <optional>
#include <vector>

#include "railwear/contact/WheelsetContactGeometry.h"

namespace railwear {

class ContactTable {
public:
    struct Options {
        double lateralRange = 15e-3;      ///< table covers −range ≤ y ≤ range [m]
        int lateralNodes = 401;
        std::vector<double> yawNodes{0.0};  ///< |yaw| nodes [rad], ascending from 0
        /// Points of neighbouring nodes further apart than this on the rail are different points,
        /// unless the floors of their basins overlap.
        double matchDistance = 3e-3;
        bool operator==(const Options& o) const {
            return lateralRange == o.lateralRange && lateralNodes == o.lateralNodes && yawNodes == o.yawNodes &&
                   matchDistance == o.matchDistance;
        }
    };

    ContactTable(const WheelsetContactGeometry& geometry, Options options);
    explicit ContactTable(const WheelsetContactGeometry& geometry)
        : ContactTable(geometry, Options{}) {}

    ContactTable(const ContactTable&) = default;
    ContactTable(ContactTable&&) noexcept = default;
    ContactTable& operator=(ContactTable&&) noexcept = default;
    /// Where this table's storage must grow for the copy, grows it with a quarter to spare: the
    /// separation functions take about 100 MB at the dynamics defaults, fresh pages cost several
    /// times their copy (0.3 s against 6 ms on the development machine), and tables copied from
    /// one another again and again differ a little in size.
    ContactTable& operator=(const ContactTable& other);

    /// Recomputes the nodes from the geometry's current profiles (in the same storage): at once
    /// the first two yaw rows and those that look-ups needed since the last rebuild (after
    /// construction: every row), in parallel, each into its own storage; the others when
    /// prepare() first needs them. Each row is marched from the centre outwards, a node starting
    /// from the rolls of the two nodes inside it.
    void rebuild(const WheelsetContactGeometry& geometry);

    /// Builds the yaw rows that a look-up at `yaw` reads where a rebuild left them for later,
    /// from `geometry` (the one the table was last rebuilt from), and notes them as needed, so
    /// that the next rebuild recomputes them at once. Several threads may call it at once.
    void prepare(const WheelsetContactGeometry& geometry, double yaw) const;

    /// Notes as needed the yaw rows that `copy` (a copy of this table serving another section)
    /// needed, so that this table's next rebuild computes them at once for the next copy.
    void noteNeedsOf(const ContactTable& copy) const;

    /// Rigid-contact geometry at lateral displacement y and yaw. Returns false outside the
    /// table's lateral range (yaw beyond the last node is clamped to it). Where the rigid
    /// contact cannot be found far out (a wheel climbing off its rail), the range ends before.
    /// @throws Error if a yaw row it reads waits for prepare().
    bool lookup(double y, double yaw, WheelsetContact& out) const;

    /// The rigid-contact geometry whose wheels lie across their rails where those of `pose` do:
    /// at y' with y' + r·φ_rigid(y') = y + r·φ (r the wheels' nominal rolling radius [m]), so
    /// that a roll of `pose` away from the rigid one is left as a tilt. Returns false where y'
    /// is outside the table's range. @throws Error if a yaw row it reads waits for prepare().
    bool lookupAligned(const WheelsetPose& pose, double radius, WheelsetContact& out) const;

    /// The lateral range covered at zero yaw: the options' range, less where a wheel climbed
    /// off its rail (at larger yaw it may end sooner).
    double lateralMin() const { return -options_.lateralRange + rows_.front().first * lateralStep_; }
    double lateralMax() const { return -options_.lateralRange + rows_.front().last * lateralStep_; }
    const Options& options() const { return options_; }

private:
    struct NodePoint {
        ContactPointGeometry geometry;
        std::uint32_t offset = 0;  // into its yaw row's pool
        std::uint32_t count = 0;
        double origin = 0.0;
        /// Rail arcs where the separation stays within kBasinDepth of its minimum [m]: on a
        /// conformal worn tread the minimum wanders millimetres between nodes within this floor.
        double floorLo = 0.0, floorHi = 0.0;
    };
    /// Depth of the floor of a basin [m]: points of neighbouring nodes whose floors overlap on
    /// the rail are one point, however far apart their minima.
    static constexpr double kBasinDepth = 20e-6;
    struct Node {
        WheelsetPose pose;
        std::array<int, 2> count{};
        std::array<std::array<NodePoint, kMaxContactPoints>, 2> points;
    };
    /// One yaw row: its nodes, their separation functions and the lateral nodes it covers.
    struct Row {
        std::vector<Node> nodes;
        std::vector<SeparationNode> pool;
        int first = 0, last = 0;  // valid lateral nodes
    };
    /// Whether a row is built from the current profiles, and whether a look-up needed it since
    /// the last rebuild. Copies carry the flags; each table has its own locks.
    struct RowState {
        std::atomic<bool> built{false}, needed{true};
        std::mutex lock;
        RowState() = default;
        RowState(const RowState& o) : built(o.built.load()), needed(o.needed.load()) {}
        RowState& operator=(const RowState& o) {
            built = o.built.load();
            needed = o.needed.load();
            return *this;
        }
    };
    /// The yaw rows that (|yaw|) falls between, their weights (in yaw² for even quantities, in
    /// yaw for odd ones) and the lateral nodes both rows cover.
    struct YawRows {
        int j = 0, j1 = 0;
        double v = 0.0, vOdd = 0.0;
        int first = 0, last = 0;
    };
    /// Where (y, yaw) falls in the grid: the rows, the lower lateral node and its weight.
    struct Cell {
        YawRows rows;
        int i = 0;
        double w = 0.0;
    };
    /// The yaw rows that |yaw| falls between (the same row twice at and beyond the ends).
    std::pair<std::size_t, std::size_t> bracket(double yaw) const;
    YawRows yawRows(double yaw) const;
    std::optional<Cell> cell(const YawRows& rows, double y) const;
    /// A pose field of yaw rows `r` at lateral node i, and blended over the cell's four nodes.
    double rowPose(const YawRows& r, int i, double WheelsetPose::*field) const;
    double blendPose(const Cell& c, double WheelsetPose::*field) const;
    /// The cell of lookupAligned()'s y' (computed once for its yaw rows), and the blend of a cell.
    std::optional<Cell> alignedCell(const WheelsetPose& pose, double radius) const;
    void fill(const Cell& c, double y, double yaw, WheelsetContact& out) const;
    void buildRow(const WheelsetContactGeometry& geometry, std::size_t row) const;

    const Node& node(int lateral, int yaw) const { return rows_[yaw].nodes[lateral]; }

    /// Within this of the centre every node must solve [m].
    static constexpr double kMinimumRange = 3e-3;

    Options options_;
    double lateralStep_ = 0.0, separationStep_ = 0.0;
    double absentGap_ = 1e-3;  // the gap of a point where a node lacks it [m]
    // Mutable: prepare() builds rows that a rebuild left for later, under their RowState's lock.
    mutable std::vector<Row> rows_;
    mutable std::vector<RowState> states_;
};

/// Normal interpenetration of a contact point for the actual pose, to first order in the
/// difference from the rigid pose: atPoint + slope·η − h(η) at contact coordinate η [m].
struct Interpenetration {
    double atPoint;  ///< at η = 0 (> 0: the surfaces overlap there) [m]
    double slope;    ///< d/dη, from the roll difference [-]
};

/// For a point of a rigid-contact state (`rigid`, e.g. from ContactTable::lookupAligned) and
/// the actual wheelset pose near it.
Interpenetration penetration(const WheelsetContact& rigid, Side side, int point,
                             const WheelsetPose& actual);

}  // namespace railwear
