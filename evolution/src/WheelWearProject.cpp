#include "railwear/evolution/WheelWearProject.h"

#include "ProjectXml.h"

#include <filesystem>

#include "railwear/contact/Error.h"
#include "railwear/contact/Quantity.h"
#include "railwear/contact/XmlFile.h"
#include "railwear/vehicles/VehicleRun.h"

namespace railwear {
namespace {

using io::XmlElement;
using D = Dimension;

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
    c.track = detail::readTrackDescription(e, file);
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
        c.identifierFile = detail::relativeTo(file, ids->requiredText("file"));
    }
    return c;
}

WearSettings wear(const XmlElement& e, const WearSettings& base) {
    e.allowAttributes({"iterations", "steps", "mileage", "interval", "symmetric-wheelsets", "symmetric-wheels",
                       "interrupt-on-degeneration", "table-tolerance", "model"});
    e.allowChildren({"parameter"});
    WearSettings w = base;
    w.iterations = e.integer("iterations", w.iterations, 1, 1000);
    w.steps = e.integer("steps", w.steps, 1, 100000);
    w.mileage = e.quantity("mileage", D::Length, w.mileage, 1.0, 1e8);
    w.interval = e.quantity("interval", D::Length, w.interval, 1e-4, 1e-2);
    w.symmetricWheelsets = e.flag("symmetric-wheelsets", w.symmetricWheelsets);
    w.symmetricWheels = e.flag("symmetric-wheels", w.symmetricWheels);
    w.interruptOnDegeneration = e.flag("interrupt-on-degeneration", w.interruptOnDegeneration);
    w.tableTolerance = e.quantity("table-tolerance", D::Length, w.tableTolerance, 0.0, 1e-3);
    w.model = e.text("model", w.model);
    for (const auto& [name, value] : detail::readWearParameters(e)) w.parameters[name] = value;
    return w;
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
    p.vehicleFile = detail::relativeTo(path, vehicle->requiredText("file"));
    if (const auto ids = vehicle->text("identifiers")) p.vehicleIdentifiers = detail::relativeTo(path, *ids);
    for (const XmlElement& c : root.children("configuration")) p.configurations.push_back(configuration(c, path));
    if (p.configurations.empty()) root.fail("a project needs at least one <configuration>");
    double total = 0.0;
    for (const WearConfiguration& c : p.configurations) total += c.weight;
    if (std::abs(total - 1.0) > 1e-6)
        root.fail("the configuration weights must add up to 1 (they add up to " + std::to_string(total) + ")");
    if (const auto w = root.child("wear")) p.wear = wear(*w, p.wear);
    if (const auto q = root.child("quick")) {
        std::set<std::string> allowed{"iterations", "steps", "mileage", "wear-length", "save-every"};
        q->allowAttributes(allowed);
        // The quick setting takes the project's wear settings and replaces what it names.
        WearSettings quick = p.wear;
        quick.iterations = q->integer("iterations", quick.iterations, 1, 1000);
        quick.steps = q->integer("steps", quick.steps, 1, 100000);
        quick.mileage = q->quantity("mileage", D::Length, quick.mileage, 1.0, 1e8);
        p.quick = quick;
        if (q->text("wear-length")) p.quickWearLength = q->quantity("wear-length", D::Length, 0.0, 1.0, 1e5);
        if (q->text("save-every")) p.quickSaveEvery = q->integer("save-every", 1, 1, 1000000);
    }
    if (const auto c = root.child("contact")) p.contact = detail::readContact(*c);
    else p.contact = RunSettings::defaultContact();
    for (const XmlElement& f : root.children("finish")) p.finish.push_back(finish(f));
    if (const auto r = root.child("results")) {
        r->allowAttributes({"directory", "save-every", "wear-depth", "records-per-revolution"});
        r->allowChildren({"rcf"});
        if (const auto d = r->text("directory")) p.resultsDirectory = detail::relativeTo(path, *d);
        p.saveEvery = r->integer("save-every", 1, 1, 1000000);
        p.saveWearDepth = r->flag("wear-depth", false);
        p.recordsPerRevolution = r->integer("records-per-revolution", 4, 1, 360);
        for (const XmlElement& w : r->children("rcf")) {
            w.allowAttributes({"wheelset", "side"});
            RcfWheels wheels;
            wheels.wheelset = w.integer("wheelset", 1, 1, 64);
            wheels.sides = detail::readSides(w, "side");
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
    if (project.quickSaveEvery) q.saveEvery = *project.quickSaveEvery;
    if (project.quickWearLength)
        for (WearConfiguration& c : q.configurations) c.length = std::min(c.length, c.wearStart + *project.quickWearLength);
    return q;
}

}  // namespace railwear
