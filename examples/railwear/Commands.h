#pragma once
// One function per railwear command; each takes the arguments after the command name and
// returns the exit status.

#include <string>
#include <vector>

namespace railwear::cli {

int runGeometry(const std::vector<std::string>& args);
int runContact(const std::vector<std::string>& args);
int runParams(const std::vector<std::string>& args);
int runSimulate(const std::vector<std::string>& args);
int runModes(const std::vector<std::string>& args);
int runWheelWear(const std::vector<std::string>& args);
int runReport(const std::vector<std::string>& args);
int runRailWear(const std::vector<std::string>& args);

}  // namespace railwear::cli
