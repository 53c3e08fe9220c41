#include "ContactCaseFile.h"

#include <filesystem>

#include "CommandLine.h"
#include "railwear/contact/XmlFile.h"
#include "railwear/contact/Error.h"
#include "railwear/contact/StandardProfiles.h"

namespace railwear::cli {
namespace {

namespace fs = std::filesystem;
using io::XmlElement;
using io::XmlFile;

Profile profileFrom(const XmlElement& e, const std::string& attribute, const std::string& fallback,
                    ProfileKind kind, const fs::path& dir, const ProfileReadOptions& options) {
    const std::string name = e.text(attribute, fallback);
    if (name.empty()) e.fail("missing required attribute", attribute);
    for (const auto& standard : standardProfileNames())
        if (standard == name) return loadProfile(name, kind);
    const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : dir / name;
    if (!fs::exists(path)) e.fail("profile file not found: " + path.string(), attribute);
    return loadProfile(path.string(), kind, options);
}

FlexibilityModel flexibilityFrom(const XmlElement& e) {
    const std::string v = e.text("flexibility", "kalker");
    if (v == "kalker") return FlexibilityModel::Kalker;
    if (v == "single") return FlexibilityModel::Single;
    if (v == "contact-blend") return FlexibilityModel::ContactBlend;
    e.fail("expected kalker, single or contact-blend, found '" + v + "'", "flexibility");
}

MarchStart marchStartFrom(const XmlElement& e) {
    const std::string v = e.text("march-start", "leading-edge");
    if (v == "leading-edge") return MarchStart::LeadingEdge;
    if (v == "whole-first-element") return MarchStart::WholeFirstElement;
    e.fail("expected leading-edge or whole-first-element, found '" + v + "'", "march-start");
}

NormalContactModel normalFrom(const XmlElement& e) {
    const std::string v = e.text("normal", "kik-piotrowski");
    if (v == "kik-piotrowski") return NormalContactModel::KikPiotrowski;
    if (v == "hertz") return NormalContactModel::Hertz;
    e.fail("expected kik-piotrowski or hertz, found '" + v + "'", "normal");
}

std::vector<Side> sidesFrom(const XmlElement& e) {
    const std::string v = e.text("side", "both");
    if (v == "left") return {Side::Left};
    if (v == "right") return {Side::Right};
    if (v == "both") return {Side::Left, Side::Right};
    e.fail("expected left, right or both, found '" + v + "'", "side");
}

ContactCase caseFrom(const XmlElement& e) {
    e.allowAttributes({"id", "side", "y-mm", "yaw-rad", "roll-rad", "fz-N", "penetration-mm",
                       "vx-mm-s", "pitch-rate-rad-s", "cksi", "ceta", "cphi-per-mm", "mu"});
    ContactCase c;
    c.id = e.requiredText("id");
    c.sides = sidesFrom(e);
    c.y = e.requiredNumber("y-mm") * 1e-3;
    c.yaw = e.number("yaw-rad", 0.0, -0.2, 0.2);
    c.roll = e.number("roll-rad");
    c.verticalForce = e.number("fz-N");
    if (const auto p = e.number("penetration-mm")) c.approach = *p * 1e-3;
    if (c.verticalForce.has_value() == c.approach.has_value())
        e.fail("give exactly one of fz-N and penetration-mm");
    if (c.verticalForce && *c.verticalForce <= 0.0) e.fail("must be positive", "fz-N");
    c.speed = e.requiredNumber("vx-mm-s") * 1e-3;
    if (c.speed <= 0.0) e.fail("the forward speed must be positive", "vx-mm-s");
    c.pitchRate = e.number("pitch-rate-rad-s");
    const auto xi = e.number("cksi"), eta = e.number("ceta"), phi = e.number("cphi-per-mm");
    if (xi || eta || phi) {
        if (c.pitchRate) e.fail("give either pitch-rate-rad-s or the creepages, not both");
        c.creepages = Creepages{xi.value_or(0.0), eta.value_or(0.0), phi.value_or(0.0) * 1e3};
    } else if (!c.pitchRate) {
        e.fail("give pitch-rate-rad-s or the creepages cksi, ceta, cphi-per-mm");
    }
    if (const auto mu = e.number("mu")) c.friction = *mu;
    return c;
}

}  // namespace

ContactStudy readContactStudy(const std::string& path, const std::optional<std::string>& profileDir) {
    const XmlFile file(path, "railwear-contact");
    const XmlElement root = file.root();
    root.allowAttributes({});
    root.allowChildren({"profiles", "track", "wheelset", "material", "friction", "model", "case"});
    const fs::path base = fs::path(path).parent_path();
    ContactStudy s;

    const auto profiles = root.child("profiles");
    if (!profiles) root.fail("missing <profiles>");
    profiles->allowAttributes({"profile-dir", "wheel", "rail", "wheel-right", "rail-right", "flange-back-mm"});
    const fs::path dir = profileDir ? fs::path(*profileDir) : base / profiles->text("profile-dir", ".");
    ProfileReadOptions wheelOptions;
    if (const auto fb = profiles->number("flange-back-mm")) wheelOptions.flangeBack = *fb * 1e-3;
    const std::string wheel = profiles->requiredText("wheel"), rail = profiles->requiredText("rail");
    const Profile lw = profileFrom(*profiles, "wheel", wheel, ProfileKind::Wheel, dir, wheelOptions);
    const Profile rw = profileFrom(*profiles, "wheel-right", wheel, ProfileKind::Wheel, dir, wheelOptions);
    const Profile lr = profileFrom(*profiles, "rail", rail, ProfileKind::Rail, dir, {});
    const Profile rr = profileFrom(*profiles, "rail-right", rail, ProfileKind::Rail, dir, {});

    TrackGauge gauge;
    if (const auto t = root.child("track")) {
        t->allowAttributes({"gauge-mm", "gauge-depth-mm", "inclination"});
        gauge.gauge = t->number("gauge-mm", 1435.0, 900.0, 2000.0) * 1e-3;
        gauge.measuringDepth = t->number("gauge-depth-mm", 14.0, 0.0, 40.0) * 1e-3;
        if (const auto incl = t->text("inclination")) {
            try {
                gauge.inclination = parseSlope(*incl, "inclination");
            } catch (const Error&) {
                t->fail("expected a slope such as 1:40 or 0.025, found '" + *incl + "'", "inclination");
            }
        }
    }
    WheelsetDimensions dims;
    if (const auto w = root.child("wheelset")) {
        w->allowAttributes({"back-to-back-mm", "nominal-radius-mm", "datum-mm"});
        dims.backToBack = w->number("back-to-back-mm", 1360.0, 900.0, 2000.0) * 1e-3;
        dims.nominalRadius = w->number("nominal-radius-mm", 460.0, 100.0, 1000.0) * 1e-3;
        dims.datumDistance = w->number("datum-mm", 70.0, 0.0, 150.0) * 1e-3;
    }
    s.geometry.emplace(lw, rw, lr, rr, dims, gauge);

    if (const auto m = root.child("material")) {
        m->allowAttributes({"youngs-modulus-GPa", "shear-modulus-GPa", "poisson-ratio"});
        auto& mat = s.model.material;
        mat.poissonRatio = m->number("poisson-ratio", 0.28, 0.0, 0.5);
        const auto e = m->number("youngs-modulus-GPa"), g = m->number("shear-modulus-GPa");
        if (e && g) m->fail("give either youngs-modulus-GPa or shear-modulus-GPa");
        if (e) mat.youngsModulus = *e * 1e9;
        if (g) mat.youngsModulus = 2.0 * *g * 1e9 * (1.0 + mat.poissonRatio);
        if (!(mat.youngsModulus > 0.0)) m->fail("the modulus must be positive");
    }
    if (const auto f = root.child("friction")) {
        f->allowAttributes({"head", "gauge-side", "gauge-side-angle-rad"});
        s.friction.head = f->number("head", 0.3, 0.0, 2.0);
        s.friction.gaugeSide = f->number("gauge-side", s.friction.head, 0.0, 2.0);
        s.friction.gaugeSideAngle = f->number("gauge-side-angle-rad", 0.35, 0.0, 1.6);
    }
    if (const auto m = root.child("model")) {
        m->allowAttributes({"normal", "flexibility", "march-start", "strip-width-mm", "min-strips",
                            "elements", "interpenetration-factor", "interpenetration"});
        s.model.normal = normalFrom(*m);
        s.model.flexibility = flexibilityFrom(*m);
        s.model.marchStart = marchStartFrom(*m);
        auto& kp = s.model.kikPiotrowski;
        kp.stripWidth = m->number("strip-width-mm", 5.0, 0.01, 100.0) * 1e-3;
        kp.minStrips = static_cast<int>(m->number("min-strips", 20, 1, kMaxStrips));
        kp.elementsPerStrip = static_cast<int>(m->number("elements", 20, 2, kMaxElementsPerStrip));
        kp.interpenetrationFactor = m->number("interpenetration-factor", 0.55, 0.05, 1.0);
        const std::string scaling = m->text("interpenetration", "constant");
        if (scaling == "constant") kp.scaling = KikPiotrowskiParameters::Scaling::Constant;
        else if (scaling == "hertz-calibrated") kp.scaling = KikPiotrowskiParameters::Scaling::HertzCalibrated;
        else m->fail("expected constant or hertz-calibrated, found '" + scaling + "'", "interpenetration");
    }
    for (const auto& c : root.children("case")) s.cases.push_back(caseFrom(c));
    if (s.cases.empty()) root.fail("no <case> elements");
    return s;
}

}  // namespace railwear::cli
