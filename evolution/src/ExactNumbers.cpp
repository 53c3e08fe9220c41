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

}  // namespace railwear::detail
