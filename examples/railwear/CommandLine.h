#pragma once
// Argument parsing for the railwear commands: `--name value` options, `--flag` switches and
// positional arguments; anything unknown is an error naming the option.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "railwear/contact/TextFile.h"

namespace railwear::cli {

class CommandLine {
public:
    /// @param args the arguments after the command name
    CommandLine(const std::vector<std::string>& args, const std::set<std::string>& valued,
                const std::set<std::string>& flags);

    std::optional<std::string> value(const std::string& name) const;
    std::string value(const std::string& name, const std::string& fallback) const;
    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    const std::vector<std::string>& positionals() const { return positionals_; }

    /// Numeric value of an option, or the fallback.
    double number(const std::string& name, double fallback) const;
    std::optional<double> number(const std::string& name) const;

private:
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
    std::vector<std::string> positionals_;
};

using io::parseNumber;
using io::parseSlope;

/// "start:step:end" (inclusive of end within rounding), or a single value.
std::vector<double> parseRange(const std::string& text, const std::string& what);

}  // namespace railwear::cli
