#pragma once
// Doubles written and read back bit for bit (hexadecimal floating point) for state files
// (internal header).

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "railwear/contact/Profile.h"

namespace railwear::detail {

/// " %a": a blank, then the number exactly.
std::string exact(double value);
/// The next token of `in` as a number written by exact(). @throws Error naming `what`
double readExact(std::istream& in, const std::string& what);

/// Profiles, exactly: "profiles N", then per profile its point count, flange back and points.
void writeProfilesExact(std::ostream& out, const std::vector<Profile>& profiles);
/// Reads what writeProfilesExact wrote for profiles like `like` (count, kinds, names).
/// @throws Error if it does not fit
std::vector<Profile> readProfilesExact(std::istream& in, const std::vector<Profile>& like);

}  // namespace railwear::detail
