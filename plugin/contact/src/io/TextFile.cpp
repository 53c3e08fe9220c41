#include "railwear/contact/TextFile.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>

#include "railwear/contact/Error.h"

namespace railwear::io {

std::vector<TextLine> readLines(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open file", path);
    std::vector<TextLine> lines;
    std::string text;
    int number = 0;
    while (std::getline(in, text)) {
        ++number;
        if (!text.empty() && text.back() == '\r') text.pop_back();
        lines.push_back({number, std::move(text)});
    }
    if (in.bad()) throw Error("read error", path);
    return lines;
}

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

namespace {

// Parses tokens from the start of s; stops at the first token that is not a number and
// returns its position (s.size() if all were numbers).
std::size_t parseTokens(std::string_view s, std::vector<double>& out) {
    out.clear();
    auto isSep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';'; };
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isSep(s[i])) ++i;
        if (i == s.size()) break;
        std::size_t j = i;
        while (j < s.size() && !isSep(s[j])) ++j;
        std::string_view token = s.substr(i, j - i);
        if (token.front() == '+') token.remove_prefix(1);
        double value = 0.0;
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (ec != std::errc() || end != token.data() + token.size()) return i;
        out.push_back(value);
        i = j;
    }
    return s.size();
}

}  // namespace

bool parseNumbers(std::string_view s, std::vector<double>& out) {
    return parseTokens(s, out) == s.size();
}

bool parseLeadingNumbers(std::string_view s, std::vector<double>& out) {
    return parseTokens(s, out) < s.size();
}

double parseNumber(const std::string& text, const std::string& what) {
    double v = 0.0;
    const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        throw Error("expected a number, found '" + text + "'", "", 0, what);
    return v;
}

double parseSlope(const std::string& text, const std::string& what) {
    const auto colon = text.find(':');
    if (colon == std::string::npos) return parseNumber(text, what);
    const double a = parseNumber(text.substr(0, colon), what), b = parseNumber(text.substr(colon + 1), what);
    if (b == 0.0) throw Error("expected a slope such as 1:40, found '" + text + "' (zero denominator)", "", 0, what);
    return a / b;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace railwear::io
