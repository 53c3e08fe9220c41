#pragma once
// Doubles written and read back bit for bit (hexadecimal floating point) for state files
// (internal header).

#include <istream>
#include <string>

namespace railwear::detail {

/// " %a": a blank, then the number exactly.
std::string exact(double value);
/// The next token of `in` as a number written by exact(). @throws Error naming `what`
double readExact(std::istream& in, const std::string& what);

}  // namespace railwear::detail
