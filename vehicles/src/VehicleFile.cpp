#include "railwear/vehicles/VehicleFile.h"

#include <filesystem>

#include "railwear/contact/Error.h"
#include "railwear/contact/Quantity.h"
#include "railwear/contact/TextFile.h"
#include "railwear/contact/XmlFile.h"

namespace railwear {
namespace {

using io::XmlElement;
using D = Dimension;

// Attribute access with units and identifier references.
class Fields {
public:
    Fields(const XmlElement& e, const Identifiers& ids) : e_(e), ids_(ids) {}

    std::vector<double> values(const std::string& attribute, D dimension) const {
        std::string text = e_.requiredText(attribute);
        const Identifier* id = nullptr;
        if (!text.empty() && text[0] == '$') {
            const auto it = ids_.find(text.substr(1));
            if (it == ids_.end()) e_.fail("unknown identifier '" + text + "'", attribute);
            id = &it->second;
            text = id->value;
        }
        try {
            return parseQuantities(text, dimension, attribute);
        } catch (const Error& err) {
            if (id) throw Error(err.message() + " (identifier " + e_.requiredText(attribute) + ")", id->file, id->line, attribute);
            e_.fail(err.message(), attribute);
        }
    }
    double value(const std::string& attribute, D dimension) const {
        const std::vector<double> v = values(attribute, dimension);
        if (v.size() != 1) e_.fail("expected one value", attribute);
        return v.front();
    }
    double value(const std::string& attribute, D dimension, double fallback) const {
        return e_.text(attribute) ? value(attribute, dimension) : fallback;
    }
    /// A name (profile, rail): the text, or the value of the identifier it names.
    std::string name(const std::string& attribute, const std::string& fallback) const {
        const std::string text = e_.text(attribute, fallback);
        if (text.empty() || text[0] != '$') return text;
        const auto it = ids_.find(text.substr(1));
        if (it == ids_.end()) e_.fail("unknown identifier '" + text + "'", attribute);
        return it->second.value;
    }
    double positive(const std::string& attribute, D dimension) const {
        const double v = value(attribute, dimension);
        if (!(v > 0.0)) e_.fail("must be positive", attribute);
        return v;
    }
    std::array<double, 3> triple(const std::string& attribute, D dimension) const {
        const std::vector<double> v = values(attribute, dimension);
        if (v.size() != 3) e_.fail("expected three values (x, y, z) with one unit", attribute);
        for (double x : v)
            if (x < 0.0) e_.fail("must not be negative", attribute);
        return {v[0], v[1], v[2]};
    }
    std::array<double, 3> triple(const std::string& attribute, D dimension, std::array<double, 3> fallback) const {
        return e_.text(attribute) ? triple(attribute, dimension) : fallback;
    }

private:
    const XmlElement& e_;
    const Identifiers& ids_;
};

struct Reader {
    const Identifiers& ids;

    Fields fields(const XmlElement& e) const { return Fields(e, ids); }

    XmlElement required(const XmlElement& parent, const std::string& name) const {
        const auto c = parent.child(name);
        if (!c) parent.fail("missing element <" + name + ">");
        return *c;
    }

    RigidBodyData body(const XmlElement& e, bool withHeight = true) const {
        e.allowAttributes(withHeight ? std::set<std::string>{"mass", "inertia", "height"}
                                     : std::set<std::string>{"mass", "inertia", "radius", "back-to-back", "profile", "profile-right",
                                                             "spin-inertia-factor"});
        const Fields f = fields(e);
        RigidBodyData b;
        b.mass = f.positive("mass", D::Mass);
        b.inertia = f.triple("inertia", D::Inertia);
        if (withHeight) b.height = f.positive("height", D::Length);
        return b;
    }

    SpringDamperData springs(const XmlElement& e, const std::set<std::string>& extra = {}) const {
        std::set<std::string> allowed{"stiffness", "damping", "lateral-spacing", "height", "rotational-stiffness"};
        allowed.insert(extra.begin(), extra.end());
        e.allowAttributes(allowed);
        const Fields f = fields(e);
        SpringDamperData s;
        s.stiffness = f.triple("stiffness", D::Stiffness);
        s.damping = f.triple("damping", D::Damping, {0.0, 0.0, 0.0});
        s.rotationalStiffness = f.triple("rotational-stiffness", D::RotationalStiffness, {0.0, 0.0, 0.0});
        s.lateralSpacing = f.value("lateral-spacing", D::Length, 0.0);
        s.height = f.value("height", D::Length, 0.0);
        return s;
    }

    WheelsetData wheelset(const XmlElement& e) const {
        WheelsetData w;
        w.body = body(e, false);
        const Fields f = fields(e);
        w.radius = f.positive("radius", D::Length);
        w.body.height = w.radius;
        w.backToBack = f.positive("back-to-back", D::Length);
        w.profile = f.name("profile", w.profile);
        if (e.text("profile-right")) w.profileRight = f.name("profile-right", "");
        w.spinInertiaFactor = f.value("spin-inertia-factor", D::Dimensionless, w.spinInertiaFactor);
        if (!(w.spinInertiaFactor >= 1.0)) e.fail("must be at least 1 (1: the true spin inertia)", "spin-inertia-factor");
        if (w.spinInertiaFactor * w.body.inertia[1] > w.body.inertia[0] + w.body.inertia[2])
            e.fail("too large: k·I_y must not exceed I_x + I_z (a rigid body's inertia)", "spin-inertia-factor");
        return w;
    }

    VehicleTrack track(const XmlElement& e) const {
        e.allowAttributes({"gauge", "gauge-depth", "inclination", "rail", "friction"});
        const Fields f = fields(e);
        VehicleTrack t;
        t.gauge = f.value("gauge", D::Length, t.gauge);
        t.measuringDepth = f.value("gauge-depth", D::Length, t.measuringDepth);
        t.inclination = e.slope("inclination", t.inclination);
        t.rail = f.name("rail", t.rail);
        t.friction = f.value("friction", D::Dimensionless, t.friction);
        return t;
    }

    TwoAxleBogieData twoAxle(const XmlElement& e) const {
        e.allowChildren({"frame", "primary", "secondary", "anti-roll-bar", "lateral-stop"});
        TwoAxleBogieData b;
        const Fields f = fields(e);
        b.wheelbase = f.positive("wheelbase", D::Length);
        b.frame = body(required(e, "frame"));
        b.primary = springs(required(e, "primary"));
        b.secondary = springs(required(e, "secondary"));
        if (const auto arb = e.child("anti-roll-bar")) {
            arb->allowAttributes({"stiffness"});
            b.antiRollBar = fields(*arb).value("stiffness", D::RotationalStiffness);
        }
        if (const auto stop = e.child("lateral-stop")) {
            stop->allowAttributes({"clearance", "stiffness"});
            const Fields s = fields(*stop);
            b.lateralStop = StopData{s.value("clearance", D::Length), s.positive("stiffness", D::Stiffness)};
        }
        return b;
    }

    ThreePieceBogieData threePiece(const XmlElement& e) const {
        e.allowChildren({"side-frame", "bolster", "bearing-adapter", "spring-set", "wedges", "centre-bowl", "side-bearers"});
        ThreePieceBogieData b;
        b.wheelbase = fields(e).positive("wheelbase", D::Length);
        b.sideFrame = body(required(e, "side-frame"));
        b.bolster = body(required(e, "bolster"));
        b.bearingAdapter = springs(required(e, "bearing-adapter"));
        b.springSet = springs(required(e, "spring-set"));
        const XmlElement wedges = required(e, "wedges");
        wedges.allowAttributes({"friction", "stick-stiffness"});
        b.wedgeFriction = fields(wedges).value("friction", D::Dimensionless);
        b.wedgeStickStiffness = fields(wedges).value("stick-stiffness", D::Stiffness, b.wedgeStickStiffness);
        const XmlElement bowl = required(e, "centre-bowl");
        b.centreBowl = springs(bowl, {"friction", "radius", "stick-stiffness"});
        b.centreBowlFriction = fields(bowl).value("friction", D::Dimensionless, b.centreBowlFriction);
        b.centreBowlRadius = fields(bowl).value("radius", D::Length, b.centreBowlRadius);
        b.centreBowlStickStiffness = fields(bowl).value("stick-stiffness", D::RotationalStiffness, b.centreBowlStickStiffness);
        const XmlElement bearers = required(e, "side-bearers");
        bearers.allowAttributes({"stiffness", "lateral-spacing", "height", "clearance", "friction", "stick-stiffness"});
        const Fields sb = fields(bearers);
        b.sideBearer.stiffness = {0.0, 0.0, sb.positive("stiffness", D::Stiffness)};
        b.sideBearer.lateralSpacing = sb.positive("lateral-spacing", D::Length);
        b.sideBearer.height = sb.positive("height", D::Length);
        b.sideBearerClearance = sb.value("clearance", D::Length, b.sideBearerClearance);
        b.sideBearerFriction = sb.value("friction", D::Dimensionless, b.sideBearerFriction);
        b.sideBearerStickStiffness = sb.value("stick-stiffness", D::Stiffness, b.sideBearerStickStiffness);
        return b;
    }
};

Identifiers declared(const XmlElement& root, const std::string& file) {
    Identifiers ids;
    for (const XmlElement& e : root.children("identifier")) {
        e.allowAttributes({"name", "value", "meaning"});
        const std::string name = e.requiredText("name");
        if (ids.count(name)) e.fail("identifier '" + name + "' declared twice", "name");
        ids[name] = {e.requiredText("value"), e.text("meaning", ""), file, e.line()};
    }
    return ids;
}

}  // namespace

Identifiers readIdentifiers(const std::string& path) {
    const io::XmlFile file(path, "railwear-identifiers");
    file.root().allowChildren({"identifier"});
    return declared(file.root(), path);
}

VehicleDescription readVehicle(const std::string& path, const Identifiers& overrides) {
    const io::XmlFile file(path, "railwear-vehicle");
    const XmlElement root = file.root();
    root.allowAttributes({"name"});
    root.allowChildren({"identifier", "track", "wheelset", "car-body", "two-axle-bogie", "three-piece-bogie"});
    VehicleDescription v;
    v.file = path;
    v.name = root.text("name", std::filesystem::path(path).stem().string());
    v.identifiers = declared(root, path);
    for (const auto& [name, id] : overrides) {
        const auto it = v.identifiers.find(name);
        if (it == v.identifiers.end())
            throw Error("the vehicle " + path + " declares no identifier '" + name + "' to override", id.file, id.line, name);
        it->second.value = id.value;
        it->second.file = id.file;
        it->second.line = id.line;
    }
    const Reader r{v.identifiers};
    if (const auto t = root.child("track")) v.track = r.track(*t);
    v.wheelset = r.wheelset(r.required(root, "wheelset"));
    v.carBody = r.body(r.required(root, "car-body"));
    const auto twoAxle = root.child("two-axle-bogie"), threePiece = root.child("three-piece-bogie");
    if (bool(twoAxle) == bool(threePiece)) root.fail("expected one <two-axle-bogie> or one <three-piece-bogie>");
    const XmlElement& bogie = twoAxle ? *twoAxle : *threePiece;
    bogie.allowAttributes({"centre-distance", "wheelbase"});
    v.bogieCentres = r.fields(bogie).positive("centre-distance", D::Length);
    if (twoAxle) v.bogie = r.twoAxle(*twoAxle);
    else v.bogie = r.threePiece(*threePiece);
    if (const auto speed = v.identifiers.find("v0"); speed != v.identifiers.end())
        v.speed = parseQuantity(speed->second.value, D::Speed, "v0");
    return v;
}

}  // namespace railwear
