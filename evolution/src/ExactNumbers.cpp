#include "ExactNumbers.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "railwear/contact/Error.h"

namespace railwear::detail {

std::string exact(double value) {
    char b[40];
    std::snprintf(b, sizeof b, " %a", value);
    return b;
}

double readExact(std::istream& in, const std::string& what) {
    std::string token;
    in >> token;
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0' || !std::isfinite(v))
        throw Error("the state file is damaged: expected a number in " + what + ", found '" + token + "'");
    return v;
}

void writeProfilesExact(std::ostream& out, const std::vector<Profile>& profiles) {
    out << "profiles " << profiles.size() << "\n";
    for (const Profile& p : profiles) {
        out << p.points().size() << " " << (p.flangeBack() ? 1 : 0) << exact(p.flangeBack().value_or(0.0)) << "\n";
        for (const Eigen::Vector2d& q : p.points()) out << exact(q.x()) << exact(q.y()) << "\n";
    }
}

std::vector<Profile> readProfilesExact(std::istream& in, const std::vector<Profile>& like) {
    std::string word;
    std::size_t n = 0;
    in >> word >> n;
    if (word != "profiles" || n != like.size()) throw Error("the state file does not fit this project (profiles)");
    std::vector<Profile> out;
    for (std::size_t k = 0; k < n; ++k) {
        std::size_t count = 0;
        int hasBack = 0;
        in >> count >> hasBack;
        const double back = readExact(in, "a profile");
        if (!in || count < 4) throw Error("the state file is damaged (profile " + std::to_string(k + 1) + ")");
        std::vector<Eigen::Vector2d> pts(count);
        for (auto& q : pts) {
            const double y = readExact(in, "a profile");
            q = {y, readExact(in, "a profile")};
        }
        Profile p(like[k].kind(), std::move(pts), like[k].name());
        if (hasBack) p.setFlangeBack(back);
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace railwear::detail
