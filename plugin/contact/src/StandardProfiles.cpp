#include "railwear/contact/StandardProfiles.h"

#include <algorithm>
#include <filesystem>

#include "railwear/contact/Error.h"

namespace railwear {

std::vector<std::string> standardProfileNames() { return {"S1002", "60E1", "UIC60", "R65", "GOST10791"}; }

Profile standardProfile(const std::string& name) {
    if (name == "S1002") return makeS1002();
    if (name == "60E1") return make60E1();
    if (name == "UIC60") return makeUic60();
    if (name == "R65") return makeR65();
    if (name == "GOST10791") return makeGostWagonWheel();
    std::string known;
    for (const auto& n : standardProfileNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown standard profile '" + name + "' (known: " + known + ")");
}

Profile loadProfile(const std::string& nameOrPath, ProfileKind kind,
                    const ProfileReadOptions& options) {
    for (const auto& n : standardProfileNames()) {
        if (n != nameOrPath) continue;
        Profile p = standardProfile(n);
        if (p.kind() != kind)
            throw Error(std::string("standard profile ") + n + " is a " + toString(p.kind()) +
                        " profile, a " + toString(kind) + " was asked for");
        return p;
    }
    ProfileReadOptions o = options;
    o.kind = kind;
    return readProfile(nameOrPath, o);
}

Profile loadProfileNamedIn(const std::string& dataFile, const std::string& nameOrPath, ProfileKind kind) {
    const auto names = standardProfileNames();
    const std::filesystem::path p(nameOrPath);
    const bool asGiven = p.is_absolute() || std::find(names.begin(), names.end(), nameOrPath) != names.end();
    return loadProfile(asGiven ? nameOrPath : (std::filesystem::path(dataFile).parent_path() / p).string(), kind);
}

}  // namespace railwear
