#pragma once
/// @file
/// Contact table: the rigid-contact geometry of a wheelset (WheelsetContactGeometry) computed
/// once over a grid of lateral displacements y and yaw angles, so that a dynamics step looks
/// contact data up instead of searching. It depends only on the profiles and is rebuilt when
/// one of them changes (every wear step), or carries a wheel's wear since its last rebuild to
/// first order (setUntabledWear, UntabledWear.h).
///
/// A rebuild recomputes at once the yaw rows that look-ups needed since the previous one (a
/// wheelset on tangent track keeps within the first two), each as far out laterally as they
/// were needed; the rest is computed when a look-up first needs it (prepare()). A row is built
/// from its centre outwards in segments of kSegmentNodes nodes, a node starting from the nodes
/// inside it, so that its content depends only on the profiles, not on how far out, when or by
/// which thread it is built: a wheelset on tangent track reads about a third of a row.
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

#include <array>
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

    /// A copy has the nodes built so far and needs nothing yet: its look-ups note their own needs.
    ContactTable(const ContactTable& other) { *this = other; }
    ContactTable(ContactTable&&) noexcept = default;
    ContactTable& operator=(ContactTable&&) noexcept = default;
    /// Where this table's storage must grow for the copy, grows it with a quarter to spare: the
    /// separation functions take about 100 MB at the dynamics defaults, fresh pages cost several
    /// times their copy (0.3 s against 6 ms on the development machine), and tables copied from
    /// one another again and again differ a little in size.
    ContactTable& operator=(const ContactTable& other);

    /// Recomputes the nodes from the geometry's current profiles (in the same storage): at once
    /// the first two yaw rows and those that look-ups needed since the last rebuild, as far out
    /// as they were needed (after construction: every row, whole), in parallel, each into its
    /// own storage; the rest when prepare() first needs it.
    void rebuild(const WheelsetContactGeometry& geometry);

    /// The wheels' wear since the last rebuild, which look-ups then carry to first order
    /// (UntabledWear.h) until the next rebuild clears it. Not while look-ups run: the contact
    /// states they fill point at it.
    void setUntabledWear(UntabledWear left, UntabledWear right) { wear_ = {std::move(left), std::move(right)}; }

    /// Builds what lookup(pose.y, pose.yaw) and lookupAligned(pose, radius) read where a
    /// rebuild left it for later — the yaw rows, and their nodes and the zero-yaw row's out to
    /// kReadMargin beyond the lateral nodes read (at y and at the aligned y'), so that
    /// lateralMin() and lateralMax() are exact within that margin — from `geometry` (the one
    /// the table was last rebuilt from), and notes them as needed, so that the next rebuild
    /// recomputes them at once. Several threads may call it at once.
    void prepare(const WheelsetContactGeometry& geometry, const WheelsetPose& pose, double radius) const;

    /// Notes as needed what `copy` (a copy of this table serving another section) needed, so
    /// that this table's next rebuild computes it at once for the next copy.
    void noteNeedsOf(const ContactTable& copy) const;

    /// Rigid-contact geometry at lateral displacement y and yaw. Returns false outside the
    /// table's lateral range (yaw beyond the last node is clamped to it). Where the rigid
    /// contact cannot be found far out (a wheel climbing off its rail), the range ends before.
    /// @throws Error if it reads nodes that wait for prepare().
    bool lookup(double y, double yaw, WheelsetContact& out) const;

    /// The rigid-contact geometry whose wheels lie across their rails where those of `pose` do:
    /// at y' with y' + r·φ_rigid(y') = y + r·φ (r the wheels' nominal rolling radius [m]), so
    /// that a roll of `pose` away from the rigid one is left as a tilt. Returns false where y'
    /// is outside the table's range. @throws Error if it reads nodes that wait for prepare().
    bool lookupAligned(const WheelsetPose& pose, double radius, WheelsetContact& out) const;
    /// prepare() and lookupAligned() in one: the same result, walking the nodes once, and the
    /// points told `geometry`'s rails (ContactPoint::rail; the look-ups above leave it null).
    /// Several threads may call it at once.
    bool lookupAligned(const WheelsetContactGeometry& geometry, const WheelsetPose& pose, double radius,
                       WheelsetContact& out) const;

    /// The lateral range covered at zero yaw: the options' range, less where a wheel climbed
    /// off its rail (at larger yaw it may end sooner). Where the zero-yaw row is not yet built
    /// out to its end, the options' range on that side.
    double lateralMin() const { return -options_.lateralRange + states_.front().first * lateralStep_; }
    double lateralMax() const { return -options_.lateralRange + states_.front().last * lateralStep_; }
    const Options& options() const { return options_; }

    /// Nodes of a row's lateral segment, and of each side of its centre segment.
    static constexpr int kSegmentNodes = 10;
    /// prepare() builds this far beyond the lateral positions a look-up reads [m].
    static constexpr double kReadMargin = 1e-3;
    /// The gap, in node spacings, from which a point that some node of a cell lacks fades in:
    /// 1 mm at the dynamics' 0.1 mm spacing, the fade with which the wheel-wear sample has run
    /// to its end.
    static constexpr double kAbsentGapSteps = 10.0;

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
        int pool = 0;  // of its separation functions, in its yaw row
        std::array<int, 2> count{};
        std::array<std::array<NodePoint, kMaxContactPoints>, 2> points;
    };
    /// One yaw row: its nodes and their separation functions, a pool per lateral segment
    /// (segment 0 the centre one, then 2k − 1 and 2k the k-th towards node 0 and towards the
    /// last node), so that building a segment moves no storage that look-ups read.
    struct Row {
        std::vector<Node> nodes;
        std::vector<std::vector<SeparationNode>> pools;
    };
    /// Sides of a row's centre: towards node 0 and towards the last node.
    enum RowSide { kLow = 0, kHigh = 1 };
    /// How far a row is built from the current profiles, and how far look-ups needed it since
    /// the last rebuild: its centre segment (built, needed) and the outer segments on each side
    /// (reach, neededReach), and the lateral nodes where a wheel left its rail (first, last:
    /// the row's ends where found, the table's ends before). A side whose end is found counts
    /// as built whole. Copies carry what is built; each table has its own locks.
    struct RowState {
        std::atomic<bool> built{false}, needed{true};
        std::array<std::atomic<int>, 2> reach{}, neededReach{};
        std::atomic<int> first{0}, last{0};
        std::mutex lock;
        RowState() = default;
        RowState(const RowState& o) { *this = o; }
        RowState& operator=(const RowState& o);
    };
    /// The yaw rows that (|yaw|) falls between, their weights (in yaw² for even quantities, in
    /// yaw for odd ones) and the lateral nodes both rows cover, as far as they are built; open
    /// where they end only because they are not built further.
    struct YawRows {
        int j = 0, j1 = 0;
        double v = 0.0, vOdd = 0.0;
        int first = 0, last = 0;
        std::array<bool, 2> open{};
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
    /// lookupAligned()'s walk to the cell of y' (computed once for its yaw rows): the cell if
    /// found, and the lowest and highest lateral nodes the walk read.
    struct AlignedWalk {
        std::optional<Cell> cell;
        int lo = 0, hi = 0;
    };
    AlignedWalk walkAligned(const YawRows& rows, const WheelsetPose& pose, double radius) const;
    /// prepare()'s building, and the walk of a look-up once it is done.
    AlignedWalk preparedWalk(const WheelsetContactGeometry& geometry, const WheelsetPose& pose, double radius) const;
    void fill(const Cell& c, double y, double yaw, WheelsetContact& out) const;
    bool fillAligned(const AlignedWalk& walk, double yaw, WheelsetContact& out) const;
    /// Whether the nodes lo..hi are built in `rows` or off them (beyond the rows' ends), and a
    /// look-up's check of the nodes it read.
    bool holds(const YawRows& rows, int lo, int hi) const;
    void requireBuilt(const YawRows& rows, int lo, int hi) const;

    /// Row building: the centre segment of a fresh row, one outer segment on a side, and the
    /// nodes from..to (in march order, from the centre outwards) of which they consist.
    void buildCentre(const WheelsetContactGeometry& geometry, std::size_t row) const;
    void buildSegment(const WheelsetContactGeometry& geometry, std::size_t row, RowSide side, int k) const;
    void buildNodes(const WheelsetContactGeometry& geometry, std::size_t row, int from, int to, int segment) const;
    /// A row's centre segment unless built, the row noted as needed.
    void buildCentreOnce(const WheelsetContactGeometry& geometry, std::size_t row) const;
    /// Notes as needed the segments of a built row that hold nodes lo..hi with readMargin()
    /// nodes to spare, and, if `build`, builds them.
    void cover(const WheelsetContactGeometry& geometry, std::size_t row, int lo, int hi, bool build) const;
    int readMargin() const;  // kReadMargin in lateral nodes
    /// Builds a built row's side out to its k-th outer segment.
    void extend(const WheelsetContactGeometry& geometry, std::size_t row, RowSide side, int k) const;
    /// The outer segment a lateral node lies in on a side (0: the centre segment), and the
    /// index of a segment's pool.
    int segmentOf(int lateral, RowSide side) const;
    /// On each side, the outer segment out to which a row holds the nodes lo..hi.
    std::array<int, 2> segmentsHolding(int lo, int hi) const;
    static int poolIndex(RowSide side, int k) { return k == 0 ? 0 : 2 * k - 1 + side; }
    /// The lateral nodes of a row that are built, lowest and highest, and whether the row ends
    /// there only because it is not built further.
    struct Span {
        int lo, hi;
        std::array<bool, 2> open;
    };
    Span builtSpan(std::size_t row) const;
    /// The lateral node below y, if y is within the table's range.
    std::optional<int> nodeAt(double y) const;

    const Node& node(int lateral, int yaw) const { return rows_[yaw].nodes[lateral]; }
    const SeparationNode* separationsOf(const Node& n, int yaw) const { return rows_[yaw].pools[n.pool].data(); }

    /// Within this of the centre every node must solve [m].
    static constexpr double kMinimumRange = 3e-3;

    Options options_;
    double lateralStep_ = 0.0, separationStep_ = 0.0;
    double absentGap_ = 1e-3;  // the gap of a point where a node lacks it [m]
    std::array<int, 2> segments_{};  // outer lateral segments of a row's sides
    std::array<UntabledWear, 2> wear_;  // of each side's wheel since the last rebuild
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
