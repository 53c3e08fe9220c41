#include "railwear/evolution/WheelWearProject.h"

#include <filesystem>

#include "railwear/contact/Error.h"
#include "railwear/contact/Quantity.h"
#include "railwear/contact/TextFile.h"
#include "railwear/contact/XmlFile.h"
#include "railwear/vehicles/VehicleRun.h"

namespace railwear {
namespace {

using io::XmlElement;
using D = Dimension;

std::string relative(const std::string& project, const std::string& path) {
    const std::filesystem::path p(path);
    return p.is_absolute() ? path : (std::filesystem::path(project).parent_path() / p).string();
}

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

WearConfiguration configuration(const XmlElement& e, const std::string& file) {
    e.allowAttributes({"name", "weight", "length", "wear-start"});
    e.allowChildren({"track", "curve", "irregularities", "speed", "identifiers"});
    WearConfiguration c;
    c.name = e.requiredText("name");
    c.weight = e.number("weight", 1.0, 0.0, 1.0);
    c.length = e.quantity("length", D::Length);
    c.wearStart = e.quantity("wear-start", D::Length, 0.0, 0.0, c.length);
    if (!(c.length > c.wearStart)) e.fail("the wear section must start before the end of the track", "wear-start");
    c.trackLength = c.length;
    if (const auto t = e.child("track")) {
        t->allowAttributes({"rail-left", "rail-right", "gauge", "gauge-depth", "inclination", "friction",
                            "friction-gauge-side", "model"});
        c.railLeft = t->text("rail-left", c.railLeft);
        c.railRight = t->text("rail-right", c.railRight);
        c.gauge.gauge = t->quantity("gauge", D::Length, c.gauge.gauge, 1.0, 1.7);
        c.gauge.measuringDepth = t->quantity("gauge-depth", D::Length, c.gauge.measuringDepth, 0.0, 0.03);
        c.gauge.inclination = t->slope("inclination", c.gauge.inclination);
        const double head = t->number("friction", 0.3, 0.0, 1.0);
        const double side = t->number("friction-gauge-side", head, 0.0, 1.0);
        for (RailFriction& f : c.friction) f.head = head, f.gaugeSide = side;
        const std::string model = t->text("model", "rigid");
        if (model == "inertial") c.trackModel = TrackModel::InertialRails;
        else if (model != "rigid") t->fail("expected rigid or inertial", "model");
    }
    for (const XmlElement& k : e.children("curve")) c.curves.push_back(curve(k));
    if (const auto irr = e.child("irregularities")) {
        irr->allowAttributes({"spectrum", "file", "seed"});
        if (const auto f = irr->text("file")) {
            c.irregularities = "file";
            c.irregularityFile = relative(file, *f);
        } else {
            c.irregularities = irr->requiredText("spectrum");
        }
        c.seed = static_cast<std::uint64_t>(irr->number("seed", 1.0, 0.0, 1e15));
    }
    for (const XmlElement& s : e.children("speed")) {
        s.allowAttributes({"value", "weight"});
        c.speeds.push_back({s.quantity("value", D::Speed, 0.0, 0.1, 120.0), s.number("weight", 1.0, 0.0, 1.0)});
    }
    if (c.speeds.empty()) e.fail("a configuration needs at least one <speed>");
    double total = 0.0;
    for (const ConfigurationSpeed& s : c.speeds) total += s.weight;
    if (std::abs(total - 1.0) > 1e-6) e.fail("the speed weights must add up to 1 (they add up to " + std::to_string(total) + ")");
    if (const auto ids = e.child("identifiers")) {
        ids->allowAttributes({"file"});
        c.identifierFile = relative(file, ids->requiredText("file"));
    }
    return c;
}

WearSettings wear(const XmlElement& e, const WearSettings& base) {
    e.allowAttributes({"iterations", "steps", "mileage", "interval", "symmetric-wheelsets", "symmetric-wheels",
                       "interrupt-on-degeneration", "model"});
    e.allowChildren({"parameter"});
    WearSettings w = base;
    w.iterations = e.integer("iterations", w.iterations, 1, 1000);
    w.steps = e.integer("steps", w.steps, 1, 100000);
    w.mileage = e.quantity("mileage", D::Length, w.mileage, 1.0, 1e8);
    w.interval = e.quantity("interval", D::Length, w.interval, 1e-4, 1e-2);
    w.symmetricWheelsets = e.flag("symmetric-wheelsets", w.symmetricWheelsets);
    w.symmetricWheels = e.flag("symmetric-wheels", w.symmetricWheels);
    w.interruptOnDegeneration = e.flag("interrupt-on-degeneration", w.interruptOnDegeneration);
    w.model = e.text("model", w.model);
    for (const XmlElement& p : e.children("parameter")) {
        p.allowAttributes({"name", "value"});
        w.parameters[p.requiredText("name")] = p.requiredNumber("value");
    }
    return w;
}

// Defaults: the reference manual's sample values (16.1.2.2), as vehicle runs use them.
ContactModel contact(const XmlElement& e) {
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

FinishCondition finish(const XmlElement& e) {
    e.allowAttributes({"parameter", "below", "above"});
    FinishCondition f;
    f.parameter = e.requiredText("parameter");
    static const std::vector<std::string> lower{"Sd", "qR", "St"}, upper{"Sh", "Tw", "dSd", "dSt"};
    const bool isLower = std::find(lower.begin(), lower.end(), f.parameter) != lower.end();
    const bool isUpper = std::find(upper.begin(), upper.end(), f.parameter) != upper.end();
    if (!isLower && !isUpper) e.fail("expected one of Sd, Sh, qR, Tw, St, dSd, dSt", "parameter");
    f.below = isLower;
    f.limit = e.quantity(isLower ? "below" : "above", D::Length);
    return f;
}

}  // namespace

WheelWearProject readWheelWearProject(const std::string& path) {
    const io::XmlFile file(path, "railwear-wheel-wear");
    const XmlElement root = file.root();
    root.allowAttributes({"name"});
    root.allowChildren({"vehicle", "configuration", "wear", "quick", "contact", "finish", "results", "threads"});
    WheelWearProject p;
    p.file = path;
    p.name = root.text("name", std::filesystem::path(path).stem().string());
    const auto vehicle = root.child("vehicle");
    if (!vehicle) root.fail("missing element <vehicle>");
    vehicle->allowAttributes({"file", "identifiers"});
    p.vehicleFile = relative(path, vehicle->requiredText("file"));
    if (const auto ids = vehicle->text("identifiers")) p.vehicleIdentifiers = relative(path, *ids);
    for (const XmlElement& c : root.children("configuration")) p.configurations.push_back(configuration(c, path));
    if (p.configurations.empty()) root.fail("a project needs at least one <configuration>");
    double total = 0.0;
    for (const WearConfiguration& c : p.configurations) total += c.weight;
    if (std::abs(total - 1.0) > 1e-6)
        root.fail("the configuration weights must add up to 1 (they add up to " + std::to_string(total) + ")");
    if (const auto w = root.child("wear")) p.wear = wear(*w, p.wear);
    if (const auto q = root.child("quick")) {
        std::set<std::string> allowed{"iterations", "steps", "mileage", "wear-length"};
        q->allowAttributes(allowed);
        // The quick setting takes the project's wear settings and replaces what it names.
        WearSettings quick = p.wear;
        quick.iterations = q->integer("iterations", quick.iterations, 1, 1000);
        quick.steps = q->integer("steps", quick.steps, 1, 100000);
        quick.mileage = q->quantity("mileage", D::Length, quick.mileage, 1.0, 1e8);
        p.quick = quick;
        if (q->text("wear-length")) p.quickWearLength = q->quantity("wear-length", D::Length, 0.0, 1.0, 1e5);
    }
    if (const auto c = root.child("contact")) p.contact = contact(*c);
    else p.contact = RunSettings::defaultContact();
    for (const XmlElement& f : root.children("finish")) p.finish.push_back(finish(f));
    if (const auto r = root.child("results")) {
        r->allowAttributes({"directory", "save-every", "wear-depth", "records-per-revolution"});
        r->allowChildren({"rcf"});
        if (const auto d = r->text("directory")) p.resultsDirectory = relative(path, *d);
        p.saveEvery = r->integer("save-every", 1, 1, 1000000);
        p.saveWearDepth = r->flag("wear-depth", false);
        p.recordsPerRevolution = r->integer("records-per-revolution", 4, 1, 360);
        for (const XmlElement& w : r->children("rcf")) {
            w.allowAttributes({"wheelset", "side"});
            RcfWheels wheels;
            wheels.wheelset = w.integer("wheelset", 1, 1, 64);
            const std::string side = w.text("side", "both");
            if (side != "left" && side != "right" && side != "both") w.fail("expected left, right or both", "side");
            wheels.sides = {side != "right", side != "left"};
            p.rcf.push_back(wheels);
        }
    }
    if (const auto t = root.child("threads")) {
        t->allowAttributes({"value"});
        p.threads = t->integer("value", 0, 0, 256);
    }
    makeWearModel(p.wear.model, p.wear.parameters, path, root.child("wear") ? root.child("wear")->line() : 0);
    return p;
}

WheelWearProject quickProject(const WheelWearProject& project) {
    WheelWearProject q = project;
    if (project.quick) q.wear = *project.quick;
    if (project.quickWearLength)
        for (WearConfiguration& c : q.configurations) c.length = std::min(c.length, c.wearStart + *project.quickWearLength);
    return q;
}

}  // namespace railwear
