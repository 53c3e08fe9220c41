#pragma once
/// @file
/// Line-oriented reading helpers shared by the readers of profiles, cases and track data.

#include <string>
#include <string_view>
#include <vector>

namespace railwear::io {

struct TextLine {
    int number;  // 1-based line number in the file
    std::string text;
};

/// All lines of a text file, without line terminators. @throws Error if unreadable.
std::vector<TextLine> readLines(const std::string& path);

std::string_view trim(std::string_view s);

/// Parses every token of `s` (separated by blanks, tabs, commas or semicolons) as a number.
/// Returns false if any token is not a number; `out` then holds the numbers before it.
bool parseNumbers(std::string_view s, std::vector<double>& out);

/// Parses the leading numeric tokens of `s` into `out`; returns true if text follows them.
bool parseLeadingNumbers(std::string_view s, std::vector<double>& out);

/// The whole of `text` as one finite number. @throws Error naming `what` otherwise.
double parseNumber(const std::string& text, const std::string& what);

/// A slope written "1:40" or as a number (0.025). @throws Error naming `what` for anything else,
/// a zero denominator included.
double parseSlope(const std::string& text, const std::string& what);

/// Lower-case copy.
std::string lower(std::string_view s);

}  // namespace railwear::io
