#include "railwear/contact/ContactTable.h"

#include <tbb/parallel_for.h>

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

ContactTable& ContactTable::operator=(const ContactTable& other) {
    if (this == &other) return *this;
    options_ = other.options_;
    lateralStep_ = other.lateralStep_;
    separationStep_ = other.separationStep_;
    absentGap_ = other.absentGap_;
    states_ = other.states_;
    rows_.resize(other.rows_.size());
    for (std::size_t j = 0; j < rows_.size(); ++j) {
        if (!states_[j].built) continue;  // built when needed, from this table's geometry
        Row& row = rows_[j];
        const Row& from = other.rows_[j];
        row.first = from.first;
        row.last = from.last;
        row.nodes = from.nodes;
        reserveWithRoom(row.pool, from.pool.size());
        row.pool.assign(from.pool.begin(), from.pool.end());
    }
    return *this;
}

void ContactTable::rebuild(const WheelsetContactGeometry& geometry) {
    lateralStep_ = 2.0 * options_.lateralRange / (options_.lateralNodes - 1);
    separationStep_ = geometry.options().separationStep;
    absentGap_ = geometry.options().candidateGapLimit;
    const std::size_t n = options_.yawNodes.size();
    rows_.resize(n);
    states_.resize(n);
    std::vector<std::size_t> now;
    for (std::size_t j = 0; j < n; ++j) {
        if (j < 2 || states_[j].needed) now.push_back(j);  // a look-up at zero yaw reads rows 0 and 1
        states_[j].built = false;
        states_[j].needed = false;
    }
    tbb::parallel_for(std::size_t(0), now.size(), [&](std::size_t m) { buildRow(geometry, now[m]); });
    for (std::size_t j : now) states_[j].built = true;
}

void ContactTable::prepare(const WheelsetContactGeometry& geometry, double yaw) const {
    const auto [j, j1] = bracket(yaw);
    for (std::size_t r : {j, j1}) {
        RowState& state = states_[r];
        if (!state.needed.load(std::memory_order_relaxed)) state.needed.store(true, std::memory_order_relaxed);
        if (state.built.load(std::memory_order_acquire)) continue;
        const std::lock_guard<std::mutex> hold(state.lock);
        if (state.built.load(std::memory_order_relaxed)) continue;  // another thread built it meanwhile
        buildRow(geometry, r);
        state.built.store(true, std::memory_order_release);
    }
}

void ContactTable::noteNeedsOf(const ContactTable& copy) const {
    for (std::size_t j = 0; j < states_.size() && j < copy.states_.size(); ++j)
        if (copy.states_[j].needed.load(std::memory_order_relaxed)) states_[j].needed.store(true, std::memory_order_relaxed);
}

void ContactTable::buildRow(const WheelsetContactGeometry& geometry, std::size_t j) const {
    const int ny = options_.lateralNodes, centre = ny / 2;
    Row& row = rows_[j];
    row.nodes.assign(ny, Node{});
    row.first = 0;
    row.last = ny - 1;
    std::vector<SeparationNode>& pool = row.pool;
    pool.clear();
    ContactWorkspace ws;
    WheelsetContact contact;
    // March outwards from the centre, so that the nodes nearer the centre are solved first.
    for (int m = 0; m < ny; ++m) {
        const int i = m <= centre ? centre - m : m;
        if (i < row.first || i > row.last) continue;  // beyond where a wheel left its rail
        // Each node starts from the roll of the nodes before it, extrapolated.
        const int inward = m <= centre ? 1 : -1;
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
            (i < centre ? row.first : row.last) = i < centre ? i + 1 : i - 1;
            continue;
        }
        geometry.evaluate(pose, contact, ws);
        Node& n = row.nodes[i];
        n.pose = pose;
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
    // Lateral: inside the range both rows cover.
    r.first = std::max(rows_[j].first, rows_[j1].first);
    r.last = std::min(rows_[j].last, rows_[j1].last);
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

std::optional<ContactTable::Cell> ContactTable::alignedCell(const WheelsetPose& pose, double radius) const {
    // F(y') = y' + r·φ_rigid(y') − (y + r·φ) is continuous, linear between the nodes, and
    // increasing wherever dφ_rigid/dy' > −1/r (a rigid roll changes by far less per metre, even
    // on hollow worn wheels). One Newton step from y lands near the root; from there the nodes
    // are walked to where F changes sign, and the root is solved in that cell. Newton alone,
    // with each cell's own slope, could cycle between two cells of very different slopes (the
    // rigid contact jumping to the flange) and stop 0.3 mm short of the root in one evaluation
    // and not in the next: the full sample's worn flange in R350 switched a wheel's load between
    // 25 and 650 kN across microseconds. The root lies beyond the table if F keeps its sign at
    // the end; a wheelset beyond the table itself is off it, whatever its roll.
    const YawRows rows = yawRows(pose.yaw);
    const std::optional<Cell> start = cell(rows, pose.y);
    if (!start) return std::nullopt;
    const double target = pose.y + radius * pose.roll;
    auto f = [&](int i) { return -options_.lateralRange + i * lateralStep_ + radius * rowPose(rows, i, &WheelsetPose::roll) - target; };
    int i = start->i;
    double fLo = f(i), fHi = f(i + 1);
    if (fHi > fLo) {  // Newton's step in the start cell
        const double u = i - fLo / (fHi - fLo);
        const int next = static_cast<int>(std::clamp(std::floor(u), double(rows.first), double(rows.last - 1)));
        if (next != i) {
            i = next;
            fLo = f(i);
            fHi = f(i + 1);
        }
    }
    for (; fLo > 0.0; fHi = fLo, fLo = f(--i))
        if (i == rows.first) return std::nullopt;
    for (; fHi < 0.0; fLo = fHi, fHi = f(++i + 1))
        if (i + 1 == rows.last) return std::nullopt;
    return Cell{rows, i, fHi > fLo ? -fLo / (fHi - fLo) : 0.0};
}

bool ContactTable::lookupAligned(const WheelsetPose& pose, double radius, WheelsetContact& out) const {
    const std::optional<Cell> c = alignedCell(pose, radius);
    if (!c) return false;
    fill(*c, -options_.lateralRange + (c->i + c->w) * lateralStep_, pose.yaw, out);
    return true;
}

bool ContactTable::lookup(double y, double yaw, WheelsetContact& out) const {
    const std::optional<Cell> c = cell(yawRows(yaw), y);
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
    const SeparationNode *pool = rows_[j].pool.data(), *pool1 = rows_[j1].pool.data();
    std::array<Source, 4> sources{{{&node(i, j), pool, (1 - w) * (1 - v), (1 - w) * (1 - vOdd)},
                                   {&node(i + 1, j), pool, w * (1 - v), w * (1 - vOdd)},
                                   {&node(i, j1), pool1, (1 - w) * v, (1 - w) * vOdd},
                                   {&node(i + 1, j1), pool1, w * v, w * vOdd}}};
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
            // taken there as far apart as the search looks (absentGap_): renormalised over the
            // nodes that have it, it would touch at full strength as soon as their weight is
            // above zero.
            g.gap = blend(&ContactPointGeometry::gap);
            if (id.weight < totalWeight)
                g.gap = (id.weight * g.gap + (totalWeight - id.weight) * absentGap_) / totalWeight;
            g.contactAngle = blend(&ContactPointGeometry::contactAngle);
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
            cp.separation.clear();
            cp.separation.setStep(separationStep_);
            for (int m = 0; m < id.size; ++m) {
                const Member& mb = id.members[m];
                if (mb.count < 2 || mb.weight == 0.0) continue;
                cp.separation.add({mb.nodes, mb.count, mb.origin, g.railArc - mb.geometry->railArc,
                                   mb.weight / id.weight});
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
