#include "railwear/evolution/RailWearProject.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "ProjectXml.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/Quantity.h"
#include "railwear/contact/XmlFile.h"
#include "railwear/vehicles/VehicleFile.h"
#include "railwear/vehicles/VehicleRun.h"

namespace railwear {
namespace {

using io::XmlElement;
using D = Dimension;

void requireUnitSum(const XmlElement& e, double sum, const std::string& what) {
    if (std::abs(sum - 1.0) > 1e-6)
        e.fail("the weights of the " + what + " must add up to 1 (they add up to " + std::to_string(sum) + ")");
}

ParameterGroup group(const XmlElement& e) {
    e.allowAttributes({"name"});
    e.allowChildren({"alternative"});
    ParameterGroup g;
    g.name = e.requiredText("name");
    double sum = 0.0;
    for (const XmlElement& a : e.children("alternative")) {
        a.allowAttributes({"weight"});
        a.allowChildren({"set"});
        GroupAlternative alt;
        alt.weight = a.number("weight", 1.0, 0.0, 1.0);
        for (const XmlElement& v : a.children("set")) {
            v.allowAttributes({"identifier", "value"});
            alt.values.push_back({v.requiredText("identifier"), v.requiredText("value"), v.line()});
            alt.label += (alt.label.empty() ? "" : ", ") + alt.values.back().identifier + "=" + alt.values.back().value;
        }
        if (alt.values.empty()) a.fail("an alternative sets at least one identifier (<set identifier=.. value=../>)");
        sum += alt.weight;
        g.alternatives.push_back(std::move(alt));
    }
    if (g.alternatives.empty()) e.fail("a group needs at least one <alternative>");
    for (std::size_t k = 1; k < g.alternatives.size(); ++k) {
        std::vector<std::string> a, b;
        for (const auto& v : g.alternatives[0].values) a.push_back(v.identifier);
        for (const auto& v : g.alternatives[k].values) b.push_back(v.identifier);
        if (a != b) e.fail("every alternative of a group sets the same identifiers, in the same order");
    }
    requireUnitSum(e, sum, "group's alternatives");
    return g;
}

VehicleFamily family(const XmlElement& e, const std::string& file) {
    e.allowAttributes({"name", "vehicle", "weight"});
    e.allowChildren({"group"});
    VehicleFamily f;
    f.vehicleFile = detail::relativeTo(file, e.requiredText("vehicle"));
    f.name = e.text("name", std::filesystem::path(f.vehicleFile).stem().string());
    f.weight = e.number("weight", 1.0, 0.0, 1.0);
    for (const XmlElement& g : e.children("group")) f.groups.push_back(group(g));
    return f;
}

RailWearSettings wear(const XmlElement& e, const RailWearSettings& base, std::set<std::string> allowed = {}) {
    allowed.insert({"iterations", "tonnage", "interval", "section-start", "section-end", "interrupt-on-degeneration", "model"});
    e.allowAttributes(allowed);
    e.allowChildren({"parameter"});
    RailWearSettings w = base;
    w.iterations = e.integer("iterations", w.iterations, 1, 100000);
    w.tonnage = e.quantity("tonnage", D::Mass, w.tonnage, 1e3, 1e12);
    w.interval = e.quantity("interval", D::Length, w.interval, 1e-4, 1e-2);
    w.sectionBegin = e.quantity("section-start", D::Length, w.sectionBegin, 0.0, 1e6);
    w.sectionEnd = e.quantity("section-end", D::Length, w.sectionEnd, 0.0, 1e6);
    if (!(w.sectionEnd > w.sectionBegin)) e.fail("the wear section must end after it starts", "section-end");
    w.interruptOnDegeneration = e.flag("interrupt-on-degeneration", w.interruptOnDegeneration);
    w.model = e.text("model", w.model);
    for (const auto& [name, value] : detail::readWearParameters(e)) w.parameters[name] = value;
    return w;
}

// Each alternative on its own: its vehicle identifiers read into the family's vehicle.
void check(const RailWearProject& p) {
    for (const VehicleFamily& f : p.families)
        for (const ParameterGroup& g : f.groups)
            for (const GroupAlternative& a : g.alternatives) {
                const ExperimentSettings s = experimentSettings(p, a.values);
                if (!s.vehicle.empty()) readVehicle(f.vehicleFile, s.vehicle);
            }
}

}  // namespace

ExperimentSettings experimentSettings(const RailWearProject& project, const std::vector<ParameterValue>& values) {
    ExperimentSettings s;
    s.friction = project.track.friction;
    for (const ParameterValue& v : values) {
        auto number = [&](Dimension d, double low, double high) {
            try {
                const double x = parseQuantity(v.value, d, v.identifier);
                if (!(x >= low && x <= high)) throw Error("out of range");
                return x;
            } catch (const Error& e) {
                throw Error("'" + v.value + "' is not a valid " + v.identifier + " (" + e.message() + ")", project.file,
                            v.line, v.identifier);
            }
        };
        if (v.identifier == "speed") s.speed = number(D::Speed, 0.1, 120.0);
        else if (v.identifier == "friction-left") s.friction[0].head = number(D::Dimensionless, 0.0, 1.0);
        else if (v.identifier == "friction-right") s.friction[1].head = number(D::Dimensionless, 0.0, 1.0);
        else if (v.identifier == "friction-left-side") s.friction[0].gaugeSide = number(D::Dimensionless, 0.0, 1.0);
        else if (v.identifier == "friction-right-side") s.friction[1].gaugeSide = number(D::Dimensionless, 0.0, 1.0);
        else s.vehicle[v.identifier] = Identifier{v.value, "", project.file, v.line};
    }
    return s;
}

RailWearOutputs outputs(const XmlElement& e) {
    e.allowAttributes({"save-every", "wear-depth", "variables-every", "variables-interval"});
    e.allowChildren({"rcf"});
    RailWearOutputs o;
    o.saveEvery = e.integer("save-every", 1, 1, 100000);
    o.wearDepth = e.flag("wear-depth", false);
    o.variablesEvery = e.integer("variables-every", 0, 0, 100000);
    o.variablesInterval = e.quantity("variables-interval", D::Time, 0.01, 1e-4, 1.0);
    const auto rcf = e.children("rcf");
    if (rcf.size() > 1) rcf[1].fail("one <rcf> per project (its rail attribute names left, right or both)");
    for (const XmlElement& r : rcf) {
        r.allowAttributes({"rail", "sections"});
        o.rcfRails = detail::readSides(r, "rail");
        o.rcfSections = r.integer("sections", 100, 1, 100000);
    }
    return o;
}

RailWearProject readRailWearProject(const std::string& path) {
    const io::XmlFile file(path, "railwear-rail-wear");
    const XmlElement root = file.root();
    root.allowAttributes({"name"});
    root.allowChildren({"family", "track", "curve", "irregularities", "contact", "wear", "quick", "results", "threads"});
    RailWearProject p;
    p.file = path;
    p.name = root.text("name", std::filesystem::path(path).stem().string());
    double sum = 0.0;
    for (const XmlElement& f : root.children("family")) {
        p.families.push_back(family(f, path));
        sum += p.families.back().weight;
    }
    if (p.families.empty()) root.fail("a project needs at least one <family>");
    requireUnitSum(root, sum, "families");
    p.track = detail::readTrackDescription(root, path);
    p.contact = root.child("contact") ? detail::readContact(*root.child("contact")) : RunSettings::defaultContact();
    if (const auto w = root.child("wear")) p.wear = wear(*w, p.wear);
    if (const auto q = root.child("quick")) {
        p.quick = wear(*q, p.wear, {"track-model", "damping-ratio"});
        if (q->text("track-model")) p.quickTrackModel = detail::readTrackModel(*q, "track-model");
        if (q->text("damping-ratio")) p.quickDampingRatio = q->quantity("damping-ratio", D::Time, 0.0, 0.0, 0.1);
    }
    if (const auto r = root.child("results")) p.outputs = outputs(*r);
    if (const auto t = root.child("threads")) {
        t->allowAttributes({"value"});
        p.threads = t->integer("value", 0, 0, 256);
    }
    const auto w = root.child("wear");
    makeWearModel(p.wear.model, p.wear.parameters, path, w ? w->line() : 0);
    check(p);
    return p;
}

RailWearProject quickProject(const RailWearProject& project) {
    RailWearProject q = project;
    if (project.quick) q.wear = *project.quick;
    if (project.quickTrackModel) q.track.trackModel = *project.quickTrackModel;
    if (project.quickDampingRatio) q.contact.kikPiotrowski.dampingRatio = *project.quickDampingRatio;
    return q;
}

std::vector<RailWearExperiment> railWearExperiments(const RailWearProject& project, std::size_t family) {
    const VehicleFamily& f = project.families.at(family);
    std::vector<RailWearExperiment> out{RailWearExperiment{family, 1.0, {}, {}}};
    for (const ParameterGroup& g : f.groups) {
        std::vector<RailWearExperiment> next;
        for (const RailWearExperiment& e : out)
            for (const GroupAlternative& a : g.alternatives) {
                RailWearExperiment x = e;
                x.weight *= a.weight;
                x.values.insert(x.values.end(), a.values.begin(), a.values.end());
                x.labels.push_back(a.label);
                next.push_back(std::move(x));
            }
        out = std::move(next);
    }
    return out;
}

std::string describeAlternatives(const RailWearProject& project) {
    std::string out;
    char b[160];
    std::size_t total = 0;
    double weightSum = 0.0;
    for (std::size_t i = 0; i < project.families.size(); ++i) {
        const VehicleFamily& f = project.families[i];
        const auto experiments = railWearExperiments(project, i);
        std::snprintf(b, sizeof b, "family %zu '%s' (%s), weight %.4g: %zu experiments\n", i + 1, f.name.c_str(),
                      f.vehicleFile.c_str(), f.weight, experiments.size());
        out += b;
        for (const ParameterGroup& g : f.groups) {
            out += "  group " + g.name + ":";
            for (const GroupAlternative& a : g.alternatives) {
                std::snprintf(b, sizeof b, " [%s] %.4g;", a.label.c_str(), a.weight);
                out += b;
            }
            out += "\n";
        }
        double familySum = 0.0;
        for (std::size_t j = 0; j < experiments.size(); ++j) {
            const RailWearExperiment& e = experiments[j];
            std::snprintf(b, sizeof b, "  %zu.%zu  beta %.6f  alpha*beta %.6f ", i + 1, j + 1, e.weight, f.weight * e.weight);
            out += b;
            for (const std::string& l : e.labels) out += " | " + l;
            out += "\n";
            familySum += e.weight;
        }
        std::snprintf(b, sizeof b, "  sum of beta: %.6f\n", familySum);
        out += b;
        total += experiments.size();
        weightSum += f.weight * familySum;
    }
    std::snprintf(b, sizeof b, "%zu numerical experiments per iteration; sum of alpha*beta: %.6f\n", total, weightSum);
    return out + b;
}

}  // namespace railwear
