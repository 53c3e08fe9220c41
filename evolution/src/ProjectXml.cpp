#include "ProjectXml.h"

#include <filesystem>

#include "railwear/vehicles/VehicleRun.h"

namespace railwear::detail {
namespace {

using io::XmlElement;
using D = Dimension;

CurveParameters curve(const XmlElement& e) {
    e.allowAttributes({"L1", "P11", "S1", "R1", "H1", "R12", "dY1", "smoothing"});
    CurveParameters c;
    c.leadTangent = e.quantity("L1", D::Length, 0.0, 0.0, 1e5);
    c.entryTransition = e.quantity("P11", D::Length, 0.0, 0.0, 1e4);
    c.arc = e.quantity("S1", D::Length);
    c.radius = e.quantity("R1", D::Length);
    c.cant = e.quantity("H1", D::Length, 0.0, 0.0, 0.25);
    c.exitTransition = e.quantity("R12", D::Length, 0.0, 0.0, 1e4);
    c.gaugeWidening = e.quantity("dY1", D::Length, 0.0, 0.0, 0.035);
    c.smoothing = e.quantity("smoothing", D::Length, 0.0, 0.0, 100.0);
    return c;
}

}  // namespace

std::string relativeTo(const std::string& project, const std::string& path) {
    const std::filesystem::path p(path);
    return p.is_absolute() ? path : (std::filesystem::path(project).parent_path() / p).string();
}

TrackDescription readTrackDescription(const XmlElement& e, const std::string& project) {
    TrackDescription d;
    if (const auto t = e.child("track")) {
        t->allowAttributes({"rail-left", "rail-right", "gauge", "gauge-depth", "inclination", "friction",
                            "friction-gauge-side", "model"});
        d.railLeft = t->text("rail-left", d.railLeft);
        d.railRight = t->text("rail-right", d.railRight);
        d.gauge.gauge = t->quantity("gauge", D::Length, d.gauge.gauge, 1.0, 1.7);
        d.gauge.measuringDepth = t->quantity("gauge-depth", D::Length, d.gauge.measuringDepth, 0.0, 0.03);
        d.gauge.inclination = t->slope("inclination", d.gauge.inclination);
        const double head = t->number("friction", 0.3, 0.0, 1.0);
        const double side = t->number("friction-gauge-side", head, 0.0, 1.0);
        for (RailFriction& f : d.friction) f.head = head, f.gaugeSide = side;
        d.trackModel = readTrackModel(*t, "model");
    }
    for (const XmlElement& k : e.children("curve")) d.curves.push_back(curve(k));
    if (const auto irr = e.child("irregularities")) {
        irr->allowAttributes({"spectrum", "file", "seed"});
        if (const auto f = irr->text("file")) {
            d.irregularities = "file";
            d.irregularityFile = relativeTo(project, *f);
        } else {
            d.irregularities = irr->requiredText("spectrum");
        }
        d.seed = static_cast<std::uint64_t>(irr->number("seed", 1.0, 0.0, 1e15));
    }
    return d;
}

// Defaults: the reference manual's sample values (16.1.2.2), as vehicle runs use them.
ContactModel readContact(const XmlElement& e) {
    e.allowAttributes({"youngs-modulus", "poisson-ratio", "strip-width", "min-strips", "elements",
                       "interpenetration-factor", "damping-ratio"});
    ContactModel m = RunSettings::defaultContact();
    m.material.youngsModulus = e.quantity("youngs-modulus", D::Pressure, m.material.youngsModulus, 1e10, 1e12);
    m.material.poissonRatio = e.number("poisson-ratio", m.material.poissonRatio, 0.0, 0.5);
    auto& kp = m.kikPiotrowski;
    kp.stripWidth = e.quantity("strip-width", D::Length, kp.stripWidth, 1e-4, 0.05);
    kp.minStrips = e.integer("min-strips", kp.minStrips, 4, kMaxStrips);
    kp.elementsPerStrip = e.integer("elements", kp.elementsPerStrip, 4, kMaxElementsPerStrip);
    kp.interpenetrationFactor = e.number("interpenetration-factor", kp.interpenetrationFactor, 0.1, 1.0);
    kp.dampingRatio = e.quantity("damping-ratio", D::Time, kp.dampingRatio, 0.0, 0.1);
    return m;
}

WearParameters readWearParameters(const XmlElement& e) {
    WearParameters out;
    for (const XmlElement& p : e.children("parameter")) {
        p.allowAttributes({"name", "value"});
        out[p.requiredText("name")] = p.requiredNumber("value");
    }
    return out;
}

TrackModel readTrackModel(const XmlElement& e, const char* attribute) {
    const std::string model = e.text(attribute, "rigid");
    if (model != "rigid" && model != "inertial") e.fail("expected rigid or inertial", attribute);
    return model == "inertial" ? TrackModel::InertialRails : TrackModel::RigidRails;
}

std::array<bool, 2> readSides(const XmlElement& e, const char* attribute) {
    const std::string side = e.text(attribute, "both");
    if (side != "left" && side != "right" && side != "both") e.fail("expected left, right or both", attribute);
    return {side != "right", side != "left"};
}

}  // namespace railwear::detail
