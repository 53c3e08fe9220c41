#include "railwear/contact/ContactTable.h"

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

void ContactTable::rebuild(const WheelsetContactGeometry& geometry) {
    const int ny = options_.lateralNodes;
    lateralStep_ = 2.0 * options_.lateralRange / (ny - 1);
    separationStep_ = geometry.options().separationStep;
    absentGap_ = geometry.options().candidateGapLimit;
    nodes_.assign(static_cast<std::size_t>(ny) * options_.yawNodes.size(), Node{});
    pool_.clear();
    ContactWorkspace ws;
    WheelsetContact contact;
    const int centre = ny / 2;
    first_.assign(options_.yawNodes.size(), 0);
    last_.assign(options_.yawNodes.size(), ny - 1);
    for (std::size_t j = 0; j < options_.yawNodes.size(); ++j) {
        // March outwards from the centre so that each node starts from its neighbour's roll.
        for (int m = 0; m < ny; ++m) {
            const int i = m <= centre ? centre - m : m;
            if (i < first_[j] || i > last_[j]) continue;  // beyond where a wheel left its rail
            const int neighbour = m == 0 ? -1 : (m <= centre ? i + 1 : i - 1);
            const double guess = neighbour < 0 ? 0.0 : nodes_[j * ny + neighbour].pose.roll;
            const double y = -options_.lateralRange + i * lateralStep_;
            WheelsetPose pose;
            try {
                pose = geometry.solveRigid(y, options_.yawNodes[j], std::nullopt, ws, guess);
            } catch (const Error&) {
                // Far out a wheel climbs off its rail: at this yaw the table ends there (a
                // lookup beyond is a derailment). Near the centre the profiles cannot be in
                // contact at all.
                if (std::abs(y) < kMinimumRange) throw;
                (i < centre ? first_[j] : last_[j]) = i < centre ? i + 1 : i - 1;
                continue;
            }
            geometry.evaluate(pose, contact, ws);
            Node& n = nodes_[j * ny + i];
            n.pose = pose;
            for (int s = 0; s < 2; ++s) {
                const SideContact& sc = contact.sides[s];
                n.count[s] = sc.count;
                for (int k = 0; k < sc.count; ++k) {
                    const auto& p = sc.points[k];
                    NodePoint& np = n.points[s][k];
                    np.geometry = p.geometry;
                    np.offset = static_cast<std::uint32_t>(pool_.size());
                    if (p.separation.sourceCount() == 1) {  // an evaluation has one source
                        const auto& src = p.separation.source(0);
                        pool_.insert(pool_.end(), src.nodes, src.nodes + src.count);
                        np.count = static_cast<std::uint32_t>(src.count);
                        np.origin = src.origin;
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
    double weight, oddWeight;
};

struct Identity {
    std::array<Member, 4> members;
    int size = 0;
    double weight = 0.0, oddWeight = 0.0;
};

}  // namespace

std::optional<ContactTable::Cell> ContactTable::cell(double y, double yaw) const {
    // Yaw: interpolate in yaw² between the bracketing |yaw| nodes.
    const auto& yn = options_.yawNodes;
    const double a = std::min(std::abs(yaw), yn.back());
    int j = 0;
    while (j + 2 < static_cast<int>(yn.size()) && a > yn[j + 1]) ++j;
    // Lateral: inside the range both yaw rows cover.
    const int j1 = yn.size() > 1 ? j + 1 : j;
    const int lo = std::max(first_[j], first_[j1]), hi = std::min(last_[j], last_[j1]);
    const double u = (y + options_.lateralRange) / lateralStep_;
    if (!(u >= lo) || u > hi) return std::nullopt;
    Cell c;
    c.i = std::max(0, std::min(static_cast<int>(u), hi - 1));
    c.j = j;
    c.j1 = j1;
    c.w = u - c.i;
    // Even quantities vary with yaw², the longitudinal position (odd) with yaw itself.
    c.v = yn.size() > 1 ? (a * a - yn[j] * yn[j]) / (yn[j + 1] * yn[j + 1] - yn[j] * yn[j]) : 0.0;
    c.vOdd = yn.size() > 1 ? (a - yn[j]) / (yn[j + 1] - yn[j]) : 0.0;
    return c;
}

double ContactTable::rigidRoll(const Cell& c) const {
    return (1 - c.w) * (1 - c.v) * node(c.i, c.j).pose.roll + c.w * (1 - c.v) * node(c.i + 1, c.j).pose.roll +
           (1 - c.w) * c.v * node(c.i, c.j1).pose.roll + c.w * c.v * node(c.i + 1, c.j1).pose.roll;
}

std::optional<double> ContactTable::alignedLateral(const WheelsetPose& pose, double radius) const {
    // Secant on F(y') = y' + r·φ_rigid(y') − (y + r·φ): φ_rigid grows with y', so F is monotonic,
    // and piecewise linear between the nodes, where the secant is exact.
    const double target = pose.y + radius * pose.roll;
    auto residual = [&](double y) -> std::optional<double> {
        const std::optional<Cell> c = cell(y, pose.yaw);
        if (!c) return std::nullopt;
        return y + radius * rigidRoll(*c) - target;
    };
    double y0 = pose.y;
    std::optional<double> f0 = residual(y0);
    if (!f0) return std::nullopt;
    double y1 = y0 - *f0;
    for (int iteration = 0; iteration < 8 && std::abs(*f0) > kAlignmentTolerance; ++iteration) {
        const std::optional<double> f1 = residual(y1);
        if (!f1) return std::nullopt;
        const double slope = (*f1 - *f0) / (y1 - y0);
        y0 = y1;
        f0 = f1;
        if (!(slope > 0.0)) break;
        y1 = y0 - *f0 / slope;
    }
    return y0;
}

bool ContactTable::lookupAligned(const WheelsetPose& pose, double radius, WheelsetContact& out) const {
    const std::optional<double> y = alignedLateral(pose, radius);
    return y && lookup(*y, pose.yaw, out);
}

bool ContactTable::lookup(double y, double yaw, WheelsetContact& out) const {
    const std::optional<Cell> found = cell(y, yaw);
    if (!found) return false;
    const auto [i, j, j1, w, v, vOdd] = *found;
    const double sign = yaw < 0.0 ? -1.0 : 1.0;

    struct Source {
        const Node* node;
        double weight, oddWeight;
    };
    std::array<Source, 4> sources{{{&node(i, j), (1 - w) * (1 - v), (1 - w) * (1 - vOdd)},
                                   {&node(i + 1, j), w * (1 - v), w * (1 - vOdd)},
                                   {&node(i, j1), (1 - w) * v, (1 - w) * vOdd},
                                   {&node(i + 1, j1), w * v, w * vOdd}}};
    detail::insertionSort(sources.begin(), sources.end(),
                          [](const Source& p, const Source& q) { return p.weight > q.weight; });
    int nSources = 0;
    while (nSources < 4 && (sources[nSources].weight > 0.0 || sources[nSources].oddWeight > 0.0)) ++nSources;

    out.pose = {y, 0.0, 0.0, yaw};
    double totalWeight = 0.0;
    for (int k = 0; k < nSources; ++k) totalWeight += sources[k].weight;
    for (int k = 0; k < nSources; ++k) {
        out.pose.z += sources[k].weight * sources[k].node->pose.z;
        out.pose.roll += sources[k].weight * sources[k].node->pose.roll;
    }
    for (int s = 0; s < 2; ++s) {
        // Group the nodes' points into identities by their position on the rail.
        std::array<Identity, 2 * kMaxContactPoints> ids;
        int nIds = 0;
        for (int k = 0; k < nSources; ++k) {
            const Node& n = *sources[k].node;
            for (int p = 0; p < n.count[s]; ++p) {
                const NodePoint& np = n.points[s][p];
                int match = -1;
                double nearest = options_.matchDistance;
                for (int q = 0; q < nIds; ++q) {
                    const Identity& id = ids[q];
                    if (id.members[id.size - 1].source == k) continue;  // one point per node
                    const double d = std::abs(id.members[0].geometry->railArc - np.geometry.railArc);
                    if (d < nearest) {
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
                id.members[id.size++] = {k, &np.geometry, pool_.data() + np.offset,
                                         static_cast<int>(np.count), np.origin, sources[k].weight,
                                         sources[k].oddWeight};
                id.weight += sources[k].weight;
                id.oddWeight += sources[k].oddWeight;
            }
        }
        // The heaviest identities, blended with their weights renormalised.
        detail::insertionSort(ids.begin(), ids.begin() + nIds,
                              [](const Identity& p, const Identity& q) { return p.weight > q.weight; });
        SideContact& sc = out.sides[s];
        sc.count = std::min(nIds, kMaxContactPoints);
        for (int q = 0; q < sc.count; ++q) {
            const Identity& id = ids[q];
            ContactPointGeometry g{};
            auto blend = [&](auto field) {
                double sum = 0.0;
                for (int m = 0; m < id.size; ++m) sum += id.members[m].weight * (*id.members[m].geometry).*field;
                return sum / id.weight;
            };
            // A point that some nodes lack (it appears, vanishes or merges between them) is
            // taken there as far apart as the search looks: renormalised over the nodes that
            // have it, it would touch at full strength as soon as their weight is above zero.
            g.gap = blend(&ContactPointGeometry::gap) + (1.0 - id.weight / totalWeight) * absentGap_;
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
    return true;
}

Interpenetration penetration(const WheelsetContact& rigid, Side side, int point,
                             const WheelsetPose& actual) {
    const ContactPointGeometry& g = rigid.side(side).points[point].geometry;
    // In the side frame: lateral change dy, roll change dφ about the axle centre (y_s, z) and
    // height change dz move a wheel point at (Y, Z) by (dy − dφ·(Z − z), dz + dφ·(Y − y_s)).
    // The wheel point lies the gap above the rail point. Both levers are the rolled ones: at a
    // flange, rolled 10 mrad, taking Z − z as −r puts 10 µm of lateral motion in error per
    // milliradian of dφ. y_s is the actual axle's, about which patchLoad() takes the loads'
    // moment: to first order the same as the rigid state's, it keeps the loads consistent with
    // the approach when the aligned state lies off the wheelset's y (a wheelset bouncing on
    // rolling rails lost 0.5 % of the exchanged energy with the rigid state's y_s).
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
