#include "railwear/contact/ContactTable.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>

#include "SmallSort.h"
#include "railwear/contact/Error.h"

namespace railwear {

ContactTable::ContactTable(const WheelsetContactGeometry& geometry, Options options)
    : options_(std::move(options)) {
    if (options_.lateralNodes < 2 || options_.lateralRange <= 0.0)
        throw Error("contact table needs at least two lateral nodes over a positive range");
    if (options_.yawNodes.empty() || options_.yawNodes.front() != 0.0 ||
        !std::is_sorted(options_.yawNodes.begin(), options_.yawNodes.end()))
        throw Error("contact table yaw nodes must ascend from 0");
    segments_ = {segmentOf(0, kLow), segmentOf(options_.lateralNodes - 1, kHigh)};
    rebuild(geometry);
}

namespace {

// Makes `pool` (whose nodes are about to be replaced) hold n nodes without growing, with a
// quarter to spare where it must grow.
void reserveWithRoom(std::vector<SeparationNode>& pool, std::size_t n) {
    if (pool.capacity() >= n) return;
    pool.clear();  // nothing to carry over into the new storage
    pool.reserve(n + n / 4);
}

}  // namespace

ContactTable::RowState& ContactTable::RowState::operator=(const RowState& o) {
    built = o.built.load();
    needed = o.needed.load();
    for (int d = 0; d < 2; ++d) {
        reach[d] = o.reach[d].load();
        neededReach[d] = o.neededReach[d].load();
    }
    first = o.first.load();
    last = o.last.load();
    return *this;
}

ContactTable& ContactTable::operator=(const ContactTable& other) {
    if (this == &other) return *this;
    options_ = other.options_;
    lateralStep_ = other.lateralStep_;
    separationStep_ = other.separationStep_;
    absentGap_ = other.absentGap_;
    segments_ = other.segments_;
    wear_ = other.wear_;
    states_ = other.states_;
    // What a copy needs is what its own look-ups need (noteNeedsOf() hands it back): taken
    // over, the source's needs would come back to it from every copy at every rebuild.
    for (RowState& state : states_) {
        state.needed = false;
        state.neededReach[kLow] = state.neededReach[kHigh] = 0;
    }
    rows_.resize(other.rows_.size());
    for (std::size_t j = 0; j < rows_.size(); ++j) {
        if (!states_[j].built) continue;  // built when needed, from this table's geometry
        Row& row = rows_[j];
        const Row& from = other.rows_[j];
        row.nodes = from.nodes;
        row.pools.resize(from.pools.size());
        for (std::size_t k = 0; k < row.pools.size(); ++k) {
            reserveWithRoom(row.pools[k], from.pools[k].size());
            row.pools[k].assign(from.pools[k].begin(), from.pools[k].end());
        }
    }
    return *this;
}

int ContactTable::segmentOf(int lateral, RowSide side) const {
    const int centre = options_.lateralNodes / 2;
    const int d = side == kLow ? centre - lateral : lateral - centre;
    return d <= kSegmentNodes ? 0 : (d - kSegmentNodes - 1) / kSegmentNodes + 1;
}

ContactTable::Span ContactTable::builtSpan(std::size_t row) const {
    const int ny = options_.lateralNodes, centre = ny / 2;
    const RowState& st = states_[row];
    // One load of each side's reach for both the limit and whether it is open: another thread
    // may finish the side in between.
    const int low = st.reach[kLow].load(std::memory_order_acquire);
    const int high = st.reach[kHigh].load(std::memory_order_acquire);
    return {std::max({0, centre - kSegmentNodes * (1 + low), st.first.load(std::memory_order_relaxed)}),
            std::min({ny - 1, centre + kSegmentNodes * (1 + high), st.last.load(std::memory_order_relaxed)}),
            {low < segments_[kLow], high < segments_[kHigh]}};
}

std::optional<int> ContactTable::nodeAt(double y) const {
    const double u = (y + options_.lateralRange) / lateralStep_;
    if (!(u >= 0.0 && u <= options_.lateralNodes - 1)) return std::nullopt;  // NaN too
    return static_cast<int>(u);
}

void ContactTable::rebuild(const WheelsetContactGeometry& geometry) {
    lateralStep_ = 2.0 * options_.lateralRange / (options_.lateralNodes - 1);
    separationStep_ = geometry.options().separationStep;
    // A point that some nodes of a cell lack fades in across the cell from absentGap_: the
    // fade's slope is a lateral stiffness of its own, which must not grow as the nodes close up
    // (at 1 mm over 0.05 mm, twenty times the contact's, it derailed a wagon on worn wheels), so
    // it is kAbsentGapSteps node spacings, as far as the search looks at most.
    absentGap_ = std::min(geometry.options().candidateGapLimit, kAbsentGapSteps * lateralStep_);
    wear_ = {};
    const std::size_t n = options_.yawNodes.size(), had = states_.size();
    rows_.resize(n);
    states_.resize(n);
    for (std::size_t j = had; j < n; ++j)  // a new table: every row whole
        for (RowSide side : {kLow, kHigh}) states_[j].neededReach[side] = segments_[side];
    // Within kMinimumRange of the centre every node must solve: a rebuild finds out.
    const int centre = options_.lateralNodes / 2, minimum = static_cast<int>(std::ceil(kMinimumRange / lateralStep_));
    const std::array<int, 2> least = segmentsHolding(centre - minimum, centre + minimum);
    struct Job {
        std::size_t row;
        std::array<int, 2> reach;
    };
    std::vector<Job> now;
    for (std::size_t j = 0; j < n; ++j) {
        RowState& st = states_[j];
        if (j < 2 || st.needed)  // a look-up at zero yaw reads rows 0 and 1
            now.push_back({j, {std::max(least[kLow], st.neededReach[kLow].load()),
                               std::max(least[kHigh], st.neededReach[kHigh].load())}});
        st.built = false;
        st.needed = false;
        st.neededReach[kLow] = st.neededReach[kHigh] = 0;
    }
    tbb::parallel_for(std::size_t(0), now.size(), [&](std::size_t m) {
        const Job& job = now[m];
        buildCentre(geometry, job.row);
        auto out = [&](RowSide side) {  // the two sides are independent beyond the centre segment
            for (int k = 1; k <= job.reach[side] && states_[job.row].reach[side] < k; ++k)
                buildSegment(geometry, job.row, side, k);
        };
        tbb::parallel_invoke([&] { out(kLow); }, [&] { out(kHigh); });
    });
    for (const Job& job : now) states_[job.row].built.store(true, std::memory_order_release);
}

namespace {

// Raises `value` to at least `k` (several threads may at once).
void raise(std::atomic<int>& value, int k) {
    int current = value.load(std::memory_order_relaxed);
    while (current < k && !value.compare_exchange_weak(current, k, std::memory_order_relaxed)) {}
}

}  // namespace

void ContactTable::prepare(const WheelsetContactGeometry& geometry, const WheelsetPose& pose, double radius) const {
    preparedWalk(geometry, pose, radius);
}

bool ContactTable::lookupAligned(const WheelsetContactGeometry& geometry, const WheelsetPose& pose, double radius,
                                 WheelsetContact& out) const {
    if (!fillAligned(preparedWalk(geometry, pose, radius), pose.yaw, out)) return false;
    for (Side s : {Side::Left, Side::Right})
        for (int q = 0; q < out.side(s).count; ++q) out.side(s).points[q].rail = &geometry.rail(s);
    return true;
}

ContactTable::AlignedWalk ContactTable::preparedWalk(const WheelsetContactGeometry& geometry, const WheelsetPose& pose,
                                                     double radius) const {
    const auto [j, j1] = bracket(pose.yaw);
    for (std::size_t r : {std::size_t(0), j, j1}) buildCentreOnce(geometry, r);
    // Out to a margin beyond the nodes the look-ups read: y's cell, and the aligned walk's
    // nodes, which can be known only as far as the rows are built; so until the rows a walk
    // saw hold what it read. That walk is the look-up's: built further, the rows would give it
    // the same nodes.
    const std::optional<int> at = nodeAt(pose.y);
    if (!at) return {};  // off the table: no cell, no node to build
    const int margin = readMargin();
    for (;;) {
        const YawRows rows = yawRows(pose.yaw);
        const AlignedWalk walk = walkAligned(rows, pose, radius);
        const int lo = std::min(*at, walk.lo), hi = std::max(*at + 1, walk.hi);
        // Done when the rows this walk saw held what it read (other threads may have built them
        // further since: nothing left to build then does not mean this walk had what it needed).
        const bool done = holds(rows, lo - margin, hi + margin);
        cover(geometry, j, lo, hi, !done);
        if (j1 != j) cover(geometry, j1, lo, hi, !done);
        if (!done) continue;
        // The zero-yaw row's ends tell a climbing wheel at y or y' (lateralMin, lateralMax).
        if (j != 0) cover(geometry, 0, lo, hi, true);
        return walk;
    }
}

int ContactTable::readMargin() const { return static_cast<int>(std::ceil(kReadMargin / lateralStep_)); }

void ContactTable::buildCentreOnce(const WheelsetContactGeometry& geometry, std::size_t row) const {
    RowState& state = states_[row];
    if (!state.needed.load(std::memory_order_relaxed)) state.needed.store(true, std::memory_order_relaxed);
    if (state.built.load(std::memory_order_acquire)) return;
    const std::lock_guard<std::mutex> hold(state.lock);
    if (state.built.load(std::memory_order_relaxed)) return;  // another thread built it meanwhile
    buildCentre(geometry, row);
    state.built.store(true, std::memory_order_release);
}

void ContactTable::cover(const WheelsetContactGeometry& geometry, std::size_t row, int lo, int hi, bool build) const {
    const int margin = readMargin();
    const std::array<int, 2> reach = segmentsHolding(lo - margin, hi + margin);
    for (RowSide side : {kLow, kHigh}) {
        raise(states_[row].neededReach[side], reach[side]);
        if (build) extend(geometry, row, side, reach[side]);
    }
}

std::array<int, 2> ContactTable::segmentsHolding(int lo, int hi) const {
    return {segmentOf(std::max(lo, 0), kLow), segmentOf(std::min(hi, options_.lateralNodes - 1), kHigh)};
}

void ContactTable::extend(const WheelsetContactGeometry& geometry, std::size_t row, RowSide side, int k) const {
    RowState& state = states_[row];
    if (state.reach[side].load(std::memory_order_acquire) >= k) return;
    const std::lock_guard<std::mutex> hold(state.lock);
    for (int next; (next = state.reach[side].load(std::memory_order_relaxed) + 1) <= k;)
        buildSegment(geometry, row, side, next);
}

void ContactTable::noteNeedsOf(const ContactTable& copy) const {
    for (std::size_t j = 0; j < states_.size() && j < copy.states_.size(); ++j) {
        const RowState& c = copy.states_[j];
        if (c.needed.load(std::memory_order_relaxed)) states_[j].needed.store(true, std::memory_order_relaxed);
        for (int d = 0; d < 2; ++d) raise(states_[j].neededReach[d], c.neededReach[d].load(std::memory_order_relaxed));
    }
}

void ContactTable::buildCentre(const WheelsetContactGeometry& geometry, std::size_t j) const {
    const int ny = options_.lateralNodes, centre = ny / 2;
    Row& row = rows_[j];
    RowState& state = states_[j];
    row.nodes.assign(ny, Node{});
    row.pools.resize(2 * std::max(segments_[kLow], segments_[kHigh]) + 1);
    for (auto& pool : row.pools) pool.clear();
    state.first = 0;
    state.last = ny - 1;
    buildNodes(geometry, j, centre, std::max(0, centre - kSegmentNodes), 0);
    buildNodes(geometry, j, centre + 1, std::min(ny - 1, centre + kSegmentNodes), 0);
    // A side whose end is found is whole.
    state.reach[kLow].store(state.first > 0 ? segments_[kLow] : 0, std::memory_order_release);
    state.reach[kHigh].store(state.last < ny - 1 ? segments_[kHigh] : 0, std::memory_order_release);
}

void ContactTable::buildSegment(const WheelsetContactGeometry& geometry, std::size_t j, RowSide side, int k) const {
    const int ny = options_.lateralNodes, centre = ny / 2;
    RowState& state = states_[j];
    if (side == kLow)
        buildNodes(geometry, j, centre - k * kSegmentNodes - 1, std::max(0, centre - (k + 1) * kSegmentNodes),
                   poolIndex(side, k));
    else
        buildNodes(geometry, j, centre + k * kSegmentNodes + 1,
                   std::min(ny - 1, centre + (k + 1) * kSegmentNodes), poolIndex(side, k));
    const bool ended = side == kLow ? state.first > 0 : state.last < ny - 1;
    state.reach[side].store(ended ? segments_[side] : k, std::memory_order_release);
}

void ContactTable::buildNodes(const WheelsetContactGeometry& geometry, std::size_t j, int from, int to,
                              int segment) const {
    const int centre = options_.lateralNodes / 2;
    Row& row = rows_[j];
    RowState& state = states_[j];
    std::vector<SeparationNode>& pool = row.pools[segment];
    // Scratch of the rigid search, kept per thread: a segment is too short to pay for its
    // half megabyte of fresh storage.
    thread_local ContactWorkspace ws;
    thread_local WheelsetContact contact;
    const int step = to >= from ? 1 : -1;
    for (int i = from; step > 0 ? i <= to : i >= to; i += step) {
        if (i < state.first || i > state.last) continue;  // beyond where a wheel left its rail
        // Each node starts from the roll of the nodes inside it, extrapolated: its place in the
        // march, the low side from the centre down, then the high side up (the node above the
        // centre extrapolates from the centre and the node below it).
        const int m = i <= centre ? centre - i : i;
        const int inward = i <= centre ? 1 : -1;
        double guess = 0.0;
        if (m > 0) guess = row.nodes[i + inward].pose.roll;
        if (m > 1) guess = 2.0 * guess - row.nodes[i + 2 * inward].pose.roll;
        const double y = -options_.lateralRange + i * lateralStep_;
        WheelsetPose pose;
        try {
            pose = geometry.solveRigid(y, options_.yawNodes[j], std::nullopt, ws, guess);
        } catch (const Error&) {
            // Far out a wheel climbs off its rail: at this yaw the table ends there (a lookup
            // beyond is a derailment). Near the centre the profiles cannot be in contact at all.
            if (std::abs(y) < kMinimumRange) throw;
            (i < centre ? state.first : state.last) = i < centre ? i + 1 : i - 1;
            continue;
        }
        geometry.evaluate(pose, contact, ws);
        Node& n = row.nodes[i];
        n.pose = pose;
        n.pool = segment;
        for (int s = 0; s < 2; ++s) {
            const SideContact& sc = contact.sides[s];
            n.count[s] = sc.count;
            for (int k = 0; k < sc.count; ++k) {
                const auto& p = sc.points[k];
                NodePoint& np = n.points[s][k];
                np.geometry = p.geometry;
                np.offset = static_cast<std::uint32_t>(pool.size());
                np.floorLo = np.floorHi = p.geometry.railArc;
                if (p.separation.sourceCount() == 1) {  // an evaluation has one source
                    const auto& src = p.separation.source(0);
                    pool.insert(pool.end(), src.nodes, src.nodes + src.count);
                    np.count = static_cast<std::uint32_t>(src.count);
                    np.origin = src.origin;
                    for (int q = 0; q < src.count; ++q)
                        if (src.nodes[q].h <= kBasinDepth) {
                            np.floorLo = std::min(np.floorLo, src.nodes[q].railArc);
                            np.floorHi = std::max(np.floorHi, src.nodes[q].railArc);
                        }
                }
            }
        }
    }
}

namespace {

struct Member {
    int source;
    const ContactPointGeometry* geometry;
    const SeparationNode* nodes;
    int count;
    double origin;
    double floorLo, floorHi;
    double weight, oddWeight;
};

struct Identity {
    std::array<Member, 4> members;
    int size = 0;
    double weight = 0.0, oddWeight = 0.0;
};

}  // namespace

std::pair<std::size_t, std::size_t> ContactTable::bracket(double yaw) const {
    const auto& yn = options_.yawNodes;
    const double a = std::min(std::abs(yaw), yn.back());
    std::size_t j = 0;
    while (j + 2 < yn.size() && a > yn[j + 1]) ++j;
    return {j, yn.size() > 1 ? j + 1 : j};
}

ContactTable::YawRows ContactTable::yawRows(double yaw) const {
    // Interpolate in yaw² between the bracketing |yaw| nodes, and in yaw for odd quantities.
    const auto& yn = options_.yawNodes;
    const auto [j, j1] = bracket(yaw);
    for (std::size_t r : {j, j1})
        if (!states_[r].built.load(std::memory_order_acquire))
            throw Error("contact table: the yaw row at " + std::to_string(1e3 * yn[r]) +
                        " mrad waits for prepare() since the last rebuild");
    YawRows r;
    r.j = static_cast<int>(j);
    r.j1 = static_cast<int>(j1);
    if (j1 > j) {
        const double a = std::min(std::abs(yaw), yn.back()), lo = yn[j], hi = yn[j1];
        r.v = (a * a - lo * lo) / (hi * hi - lo * lo);
        r.vOdd = (a - lo) / (hi - lo);
    }
    // Lateral: inside the range both rows cover, as far as they are built; open where a row
    // that ends there ends only because it is not built further (a row that truly ends sooner
    // closes the range, however far the other is built).
    const Span a = builtSpan(j), b = builtSpan(j1);
    r.first = std::max(a.lo, b.lo);
    r.last = std::min(a.hi, b.hi);
    r.open[kLow] = (a.lo == r.first && a.open[kLow]) || (b.lo == r.first && b.open[kLow]);
    r.open[kHigh] = (a.hi == r.last && a.open[kHigh]) || (b.hi == r.last && b.open[kHigh]);
    return r;
}

std::optional<ContactTable::Cell> ContactTable::cell(const YawRows& r, double y) const {
    const double u = (y + options_.lateralRange) / lateralStep_;
    if (!(u >= r.first) || u > r.last) return std::nullopt;
    const int i = std::max(0, std::min(static_cast<int>(u), r.last - 1));
    return Cell{r, i, u - i};
}

double ContactTable::rowPose(const YawRows& r, int i, double WheelsetPose::*field) const {
    return (1 - r.v) * node(i, r.j).pose.*field + r.v * node(i, r.j1).pose.*field;
}

double ContactTable::blendPose(const Cell& c, double WheelsetPose::*field) const {
    return (1 - c.w) * rowPose(c.rows, c.i, field) + c.w * rowPose(c.rows, c.i + 1, field);
}

ContactTable::AlignedWalk ContactTable::walkAligned(const YawRows& rows, const WheelsetPose& pose,
                                                   double radius) const {
    // F(y') = y' + r·φ_rigid(y') − (y + r·φ) is continuous, linear between the nodes, and
    // increasing wherever dφ_rigid/dy' > −1/r (a rigid roll changes by far less per metre, even
    // on hollow worn wheels). One Newton step from y lands near the root; from there the nodes
    // are walked to where F changes sign, and the root is solved in that cell. Newton alone,
    // with each cell's own slope, could cycle between two cells of very different slopes (the
    // rigid contact jumping to the flange) and stop 0.3 mm short of the root in one evaluation
    // and not in the next: the full sample's worn flange in R350 switched a wheel's load between
    // 25 and 650 kN across microseconds. The root lies beyond the table if F keeps its sign at
    // the end; a wheelset beyond the table itself is off it, whatever its roll.
    const std::optional<int> at = nodeAt(pose.y);
    if (!at) return {std::nullopt, 1, 0};  // off the table: it reads no node
    AlignedWalk walk{std::nullopt, *at, *at + 1};
    const std::optional<Cell> start = cell(rows, pose.y);
    if (!start) return walk;
    const double target = pose.y + radius * pose.roll;
    // The nodes the walk reads, and those it would go on to beyond the rows' nodes: prepare()
    // builds them, a look-up throws unless the rows end there.
    auto beyond = [&](int needed) {
        walk.lo = std::min(walk.lo, needed);
        walk.hi = std::max(walk.hi, needed);
    };
    auto f = [&](int i) {
        beyond(i);
        return -options_.lateralRange + i * lateralStep_ + radius * rowPose(rows, i, &WheelsetPose::roll) - target;
    };
    int i = start->i;
    double fLo = f(i), fHi = f(i + 1);
    if (fHi > fLo) {  // Newton's step in the start cell
        const double u = std::clamp(std::floor(i - fLo / (fHi - fLo)), -1.0, double(options_.lateralNodes));
        beyond(static_cast<int>(u));
        beyond(static_cast<int>(u) + 1);
        const int next = static_cast<int>(std::clamp(u, double(rows.first), double(rows.last - 1)));
        if (next != i) {
            i = next;
            fLo = f(i);
            fHi = f(i + 1);
        }
    }
    for (; fLo > 0.0; fHi = fLo, fLo = f(--i))
        if (i == rows.first) {
            beyond(i - 1);
            return walk;
        }
    for (; fHi < 0.0; fLo = fHi, fHi = f(++i + 1))
        if (i + 1 == rows.last) {
            beyond(i + 2);
            return walk;
        }
    walk.cell = Cell{rows, i, fHi > fLo ? -fLo / (fHi - fLo) : 0.0};
    return walk;
}

bool ContactTable::holds(const YawRows& rows, int lo, int hi) const {
    // Nodes outside the table's range are off it, built or not.
    const int a = std::max(lo, 0), b = std::min(hi, options_.lateralNodes - 1);
    return a > b || !((rows.open[kLow] && a < rows.first) || (rows.open[kHigh] && b > rows.last));
}

void ContactTable::requireBuilt(const YawRows& rows, int lo, int hi) const {
    if (holds(rows, lo, hi)) return;
    throw Error("contact table: the look-up reads lateral nodes " + std::to_string(lo) + " to " +
                std::to_string(hi) + " of the yaw rows at " + std::to_string(1e3 * options_.yawNodes[rows.j]) +
                " and " + std::to_string(1e3 * options_.yawNodes[rows.j1]) + " mrad, built only from " +
                std::to_string(rows.first) + " to " + std::to_string(rows.last) + ": prepare() was not called for it");
}

bool ContactTable::lookupAligned(const WheelsetPose& pose, double radius, WheelsetContact& out) const {
    const YawRows rows = yawRows(pose.yaw);
    const AlignedWalk walk = walkAligned(rows, pose, radius);
    requireBuilt(rows, walk.lo, walk.hi);
    return fillAligned(walk, pose.yaw, out);
}

bool ContactTable::fillAligned(const AlignedWalk& walk, double yaw, WheelsetContact& out) const {
    if (walk.cell) fill(*walk.cell, -options_.lateralRange + (walk.cell->i + walk.cell->w) * lateralStep_, yaw, out);
    return walk.cell.has_value();
}

bool ContactTable::lookup(double y, double yaw, WheelsetContact& out) const {
    const YawRows rows = yawRows(yaw);
    const std::optional<int> at = nodeAt(y);
    if (!at) return false;
    requireBuilt(rows, *at, *at + 1);
    const std::optional<Cell> c = cell(rows, y);
    if (c) fill(*c, y, yaw, out);
    return c.has_value();
}

void ContactTable::fill(const Cell& c, double y, double yaw, WheelsetContact& out) const {
    const int i = c.i, j = c.rows.j, j1 = c.rows.j1;
    const double w = c.w, v = c.rows.v, vOdd = c.rows.vOdd;
    const double sign = yaw < 0.0 ? -1.0 : 1.0;

    struct Source {
        const Node* node;
        const SeparationNode* pool;  // of its yaw row
        double weight, oddWeight;
    };
    const Node &n00 = node(i, j), &n10 = node(i + 1, j), &n01 = node(i, j1), &n11 = node(i + 1, j1);
    std::array<Source, 4> sources{{{&n00, separationsOf(n00, j), (1 - w) * (1 - v), (1 - w) * (1 - vOdd)},
                                   {&n10, separationsOf(n10, j), w * (1 - v), w * (1 - vOdd)},
                                   {&n01, separationsOf(n01, j1), (1 - w) * v, (1 - w) * vOdd},
                                   {&n11, separationsOf(n11, j1), w * v, w * vOdd}}};
    // The nodes that weigh, in a fixed order: points are matched the same way across the whole
    // cell, so the blend changes continuously with the weights.
    int nSources = 0;
    for (const Source& source : sources)
        if (source.weight > 0.0 || source.oddWeight > 0.0) sources[nSources++] = source;

    out.pose = {y, blendPose(c, &WheelsetPose::z), blendPose(c, &WheelsetPose::roll), yaw};
    double totalWeight = 0.0;
    for (int k = 0; k < nSources; ++k) totalWeight += sources[k].weight;
    for (int s = 0; s < 2; ++s) {
        // Group the nodes' points into identities by their position on the rail.
        std::array<Identity, 4 * kMaxContactPoints> ids;  // four nodes' points, none matched
        int nIds = 0;
        for (int k = 0; k < nSources; ++k) {
            const Node& n = *sources[k].node;
            for (int p = 0; p < n.count[s]; ++p) {
                const NodePoint& np = n.points[s][p];
                int match = -1;
                double nearest = HUGE_VAL;
                for (int q = 0; q < nIds; ++q) {
                    const Identity& id = ids[q];
                    if (id.members[id.size - 1].source == k) continue;  // one point per node
                    const Member& first = id.members[0];
                    const bool sameFloor = first.floorLo <= np.floorHi && np.floorLo <= first.floorHi;
                    const double d = std::abs(first.geometry->railArc - np.geometry.railArc);
                    if ((d < options_.matchDistance || sameFloor) && d < nearest) {
                        nearest = d;
                        match = q;
                    }
                }
                if (match < 0) {
                    if (nIds == static_cast<int>(ids.size())) continue;
                    match = nIds++;
                    ids[match] = Identity{};
                }
                Identity& id = ids[match];
                id.members[id.size++] = {k, &np.geometry, sources[k].pool + np.offset,
                                         static_cast<int>(np.count), np.origin, np.floorLo, np.floorHi,
                                         sources[k].weight, sources[k].oddWeight};
                id.weight += sources[k].weight;
                id.oddWeight += sources[k].oddWeight;
            }
        }
        // The heaviest identities, blended with their weights renormalised.
        detail::insertionSort(ids.begin(), ids.begin() + nIds,
                              [](const Identity& p, const Identity& q) { return p.weight > q.weight; });
        // An identity of zero weight (only in nodes whose even weight rounds to zero) has no
        // geometry to blend.
        while (nIds > 0 && !(ids[nIds - 1].weight > 0.0)) --nIds;
        SideContact& sc = out.sides[s];
        sc.count = std::min(nIds, kMaxSidePoints);
        for (int q = 0; q < sc.count; ++q) {
            const Identity& id = ids[q];
            ContactPointGeometry g{};
            auto blend = [&](auto field) {
                double sum = 0.0;
                for (int m = 0; m < id.size; ++m) sum += id.members[m].weight * (*id.members[m].geometry).*field;
                return sum / id.weight;
            };
            // A point that some nodes lack (it appears, vanishes or merges between them) is
            // taken there as absentGap_ apart (see rebuild()): renormalised over the
            // nodes that have it, it would touch at full strength as soon as their weight is
            // above zero.
            g.gap = blend(&ContactPointGeometry::gap);
            if (id.weight < totalWeight)
                g.gap = (id.weight * g.gap + (totalWeight - id.weight) * absentGap_) / totalWeight;
            g.contactAngle = blend(&ContactPointGeometry::contactAngle);
            g.railAngleRate = blend(&ContactPointGeometry::railAngleRate);
            g.rollingRadius = blend(&ContactPointGeometry::rollingRadius);
            double x = 0.0;
            for (int m = 0; m < id.size; ++m)
                x += id.members[m].oddWeight * id.members[m].geometry->longitudinal;
            g.longitudinal = id.oddWeight > 0.0 ? sign * x / id.oddWeight : 0.0;
            g.lateral = blend(&ContactPointGeometry::lateral);
            g.vertical = blend(&ContactPointGeometry::vertical);
            g.railArc = blend(&ContactPointGeometry::railArc);
            g.railLateral = blend(&ContactPointGeometry::railLateral);
            g.railVertical = blend(&ContactPointGeometry::railVertical);
            g.wheelArc = blend(&ContactPointGeometry::wheelArc);
            g.wheelLateral = blend(&ContactPointGeometry::wheelLateral);
            g.wheelVertical = blend(&ContactPointGeometry::wheelVertical);
            ContactPoint& cp = sc.points[q];
            cp.geometry = g;
            cp.rail = nullptr;  // the table keeps no rail; lookupAligned(geometry, ...) names it
            cp.separation.clear();
            cp.separation.setStep(separationStep_);
            if (!wear_[s].empty()) cp.separation.setWear(&wear_[s]);
            // The separation blends the members that carry one (a node's point may have none),
            // renormalised over them. Over all members, a view's weights summed below one and
            // scaled every sample down, its arcs and radius with it: a flank point at rail arc
            // 30.6 mm read 23.6 mm, where the worn rail's face stands vertical, and its patch
            // took that face's normal and booked its wear 10 mm of arc down the flange.
            double carried = 0.0;
            for (int m = 0; m < id.size; ++m)
                if (id.members[m].count >= 2) carried += id.members[m].weight;
            for (int m = 0; m < id.size; ++m) {
                const Member& mb = id.members[m];
                if (mb.count < 2 || mb.weight == 0.0) continue;
                cp.separation.add({mb.nodes, mb.count, mb.origin, g.railArc - mb.geometry->railArc,
                                   mb.weight / carried});
            }
        }
        // Keep lateral order of points, as the online search gives them.
        detail::insertionSort(sc.points.begin(), sc.points.begin() + sc.count,
                              [](const ContactPoint& p, const ContactPoint& q) {
                                  return p.geometry.lateral < q.geometry.lateral;
                              });
    }
}

Interpenetration penetration(const WheelsetContact& rigid, Side side, int point,
                             const WheelsetPose& actual) {
    const ContactPointGeometry& g = rigid.side(side).points[point].geometry;
    // In the side frame: lateral change dy, roll change dφ about the axle centre (y_s, z) and
    // height change dz move a wheel point at (Y, Z) by (dy − dφ·(Z − z), dz + dφ·(Y − y_s)).
    // The wheel point lies the gap above the rail point. Both levers are the rolled ones: at a
    // flange, rolled 10 mrad, taking Z − z as −r puts 10 µm of lateral motion in error per
    // milliradian of dφ. y_s is the actual axle's, as in patchLoad()'s moment: to first order
    // the same as the rigid state's, it was found to keep the loads nearer the gradient of the
    // approach when the aligned state lies off the wheelset's y (a wheelset bouncing on rolling
    // rails lost 0.5 % of the exchanged energy with the rigid state's y_s, 0.05 % with this; the
    // vertical lever stays the rigid state's, off the rolled one by dφ·(Y − y_s)).
    const double mirror = side == Side::Left ? 1.0 : -1.0;
    const double dRoll = mirror * (actual.roll - rigid.pose.roll);
    const double dy = mirror * (actual.y - rigid.pose.y);
    const double dz = actual.z - rigid.pose.z;
    const double ys = mirror * actual.y;
    const double s = std::sin(g.contactAngle), c = std::cos(g.contactAngle);
    // Approach along the normal: D_y sin δ − D_z cos δ.
    const double below = rigid.pose.z - (g.vertical + g.gap);  // −(Z − z)
    const double approach = (dy + dRoll * below) * s - (dz + dRoll * (g.lateral - ys)) * c;
    return {approach - g.gap * c, -dRoll};
}

}  // namespace railwear
