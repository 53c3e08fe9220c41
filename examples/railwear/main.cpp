// railwear: the command-line front end. Each command lives in its own file; errors in input
// are reported as "railwear: <where>: <what>" with exit status 2.

#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "Commands.h"
#include "railwear/contact/Error.h"

namespace {

void usage() {
    std::fputs(
        "usage: railwear <command> [options]\n"
        "commands:\n"
        "  geometry   contact geometry table of a wheelset on its rails (CSV on stdout)\n"
        "  contact    quasi-static wheel-rail contact cases (CSV on stdout)\n"
        "  params     wear control parameters of a wheel or rail profile (CSV on stdout)\n"
        "  simulate   a vehicle running along a track: time histories (CSV) and real-time factor\n"
        "  modes      the linearised modes of a running vehicle (CSV on stdout)\n"
        "  wheel-wear the wheel profile wear evolution of a project\n"
        "  report     the HTML report of a wheel-wear or rail-wear results directory\n"
        "  rail-wear  the rail profile wear evolution of a project (--dry-run: its experiments)\n"
        "run 'railwear <command> --help' for the options of a command\n",
        stderr);
}

}  // namespace

int main(int argc, char** argv) {
    using Command = std::function<int(const std::vector<std::string>&)>;
    const std::map<std::string, Command> commands{
        {"geometry", railwear::cli::runGeometry},
        {"contact", railwear::cli::runContact},
        {"params", railwear::cli::runParams},
        {"simulate", railwear::cli::runSimulate},
        {"modes", railwear::cli::runModes},
        {"wheel-wear", railwear::cli::runWheelWear},
        {"report", railwear::cli::runReport},
        {"rail-wear", railwear::cli::runRailWear},
    };
    if (argc < 2 || commands.find(argv[1]) == commands.end()) {
        usage();
        return 2;
    }
    try {
        return commands.at(argv[1])(std::vector<std::string>(argv + 2, argv + argc));
    } catch (const railwear::Error& e) {
        std::fprintf(stderr, "railwear: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "railwear: internal error: %s\n", e.what());
        return 3;
    }
}
