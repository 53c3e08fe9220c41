#include "CommandLine.h"

#include <charconv>
#include <cmath>

#include "railwear/contact/Error.h"

namespace railwear::cli {

CommandLine::CommandLine(const std::vector<std::string>& args,
                         const std::set<std::string>& valued,
                         const std::set<std::string>& flags) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.rfind("--", 0) != 0 || a.size() == 2) {
            positionals_.push_back(a);
            continue;
        }
        const std::string name = a.substr(2);
        if (flags.count(name)) {
            flags_.insert(name);
        } else if (valued.count(name)) {
            if (i + 1 >= args.size()) throw Error("expects a value", "", 0, a);
            values_[name] = args[++i];
        } else {
            throw Error("unknown option", "", 0, a);
        }
    }
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string CommandLine::value(const std::string& name, const std::string& fallback) const {
    return value(name).value_or(fallback);
}

std::optional<double> CommandLine::number(const std::string& name) const {
    const auto v = value(name);
    if (!v) return std::nullopt;
    return parseNumber(*v, "--" + name);
}

double CommandLine::number(const std::string& name, double fallback) const {
    return number(name).value_or(fallback);
}

std::vector<double> parseRange(const std::string& text, const std::string& what) {
    const auto c1 = text.find(':');
    if (c1 == std::string::npos) return {parseNumber(text, what)};
    const auto c2 = text.find(':', c1 + 1);
    if (c2 == std::string::npos)
        throw Error("expected start:step:end, found '" + text + "'", "", 0, what);
    const double start = parseNumber(text.substr(0, c1), what);
    const double step = parseNumber(text.substr(c1 + 1, c2 - c1 - 1), what);
    const double end = parseNumber(text.substr(c2 + 1), what);
    if (step == 0.0 || (end - start) / step < 0.0)
        throw Error("step must lead from start to end in '" + text + "'", "", 0, what);
    const int n = static_cast<int>(std::floor((end - start) / step + 1e-9)) + 1;
    if (n > 100000) throw Error("more than 100000 values in '" + text + "'", "", 0, what);
    std::vector<double> out(n);
    for (int i = 0; i < n; ++i) out[i] = start + i * step;
    return out;
}


}  // namespace railwear::cli
