#include "sensorplan/io/MovingAiMap.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "sensorplan/core/AtomicFile.h"
#include "sensorplan/core/Error.h"

namespace sensorplan {

namespace {

/// Valid map files are at most this large: every cell, a CRLF per row and a generous header and
/// tail. Anything larger is refused before it is read, so a bad file cannot exhaust memory.
constexpr std::uint64_t kMaxFileBytes = 3 * GridGraph::kMaxCells + (std::uint64_t{1} << 20);

/// A value as it appears in a message: quoted, control bytes never printed raw, long ones cut.
std::string quote(std::string_view s) {
    constexpr std::size_t kMax = 40;
    std::string out = "\"";
    out.append(s.substr(0, kMax));
    if (s.size() > kMax) out += "...";
    out += '"';
    return out;
}

/// A value as it appears in a message, unquoted, long ones cut.
std::string shown(std::string_view s) {
    const std::string q = quote(s);
    return q.substr(1, q.size() - 2);
}

std::string hexByte(unsigned char c) {
    static const char* digits = "0123456789ABCDEF";
    std::string s = "0x";
    s += digits[c >> 4];
    s += digits[c & 15];
    return s;
}

std::string describeByte(unsigned char c) {
    std::string s = "byte " + hexByte(c);
    switch (c) {
        case 0x00:
            return s + " (NUL)";
        case 0x09:
            return s + " (tab)";
        case 0x0B:
            return s + " (vertical tab)";
        case 0x0C:
            return s + " (form feed)";
        case 0x0D:
            return s + " (carriage return not followed by a line feed)";
        case 0x1B:
            return s + " (escape)";
        case 0x7F:
            return s + " (DEL)";
        default:
            break;
    }
    if (c >= 0x80) return "non-ASCII " + s;
    return s + " (control character)";
}

struct ParsedMap {
    std::string type;
    int width = 0;
    int height = 0;
    std::vector<std::string> rows;
};

class Parser {
  public:
    Parser(const std::string& text, const std::string& name) : text_(text), name_(name) {}

    ParsedMap run() {
        checkBytes();
        splitLines();
        if (lines_.empty()) fail(1, "empty file; expected \"type <word>\" on the first line");

        ParsedMap out;
        out.type = parseType();
        const int height = parseDimension(2, "height");
        const int width = parseDimension(3, "width");
        const std::uint64_t cells = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
        if (cells > GridGraph::kMaxCells)
            fail(3, "map of " + std::to_string(width) + " x " + std::to_string(height) + " = " + std::to_string(cells) +
                        " cells is too large (at most " + std::to_string(GridGraph::kMaxCells) + " cells)");
        parseMapKeyword();
        out.rows = parseRows(width, height);
        out.width = width;
        out.height = height;
        return out;
    }

  private:
    [[noreturn]] void fail(std::size_t line, const std::string& message) const {
        throw InputError(name_ + ":" + std::to_string(line) + ": " + message);
    }

    /// Binary content is reported before anything else: a header check would only confuse.
    void checkBytes() const {
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < text_.size(); ++i) {
            const auto c = static_cast<unsigned char>(text_[i]);
            if (c == '\n') {
                ++line;
                column = 1;
                continue;
            }
            const bool crlf = c == '\r' && i + 1 < text_.size() && text_[i + 1] == '\n';
            if (!crlf && (c < 0x20 || c >= 0x7F))
                fail(line, "binary content: " + describeByte(c) + " at column " + std::to_string(column) +
                               "; a map file holds only printable ASCII text");
            ++column;
        }
    }

    void splitLines() {
        std::size_t begin = 0;
        while (begin < text_.size()) {
            std::size_t end = text_.find('\n', begin);
            const std::size_t next = end == std::string::npos ? text_.size() : end + 1;
            if (end == std::string::npos) end = text_.size();
            std::size_t stop = end;
            if (stop > begin && text_[stop - 1] == '\r') --stop;
            lines_.emplace_back(text_.data() + begin, stop - begin);
            begin = next;
        }
    }

    /// The words of header line @p line (1-based); fails when the file ends before it.
    std::vector<std::string_view> words(std::size_t line, const char* expected) const {
        if (line > lines_.size())
            fail(line, "file ends after line " + std::to_string(lines_.size()) +
                           " in the header (truncated file?); expected " + expected);
        std::vector<std::string_view> out;
        const std::string_view s = lines_[line - 1];
        std::size_t i = 0;
        while (i < s.size()) {
            while (i < s.size() && s[i] == ' ') ++i;
            const std::size_t start = i;
            while (i < s.size() && s[i] != ' ') ++i;
            if (i > start) out.push_back(s.substr(start, i - start));
        }
        return out;
    }

    std::string got(std::size_t line) const {
        const std::string_view s = lines_[line - 1];
        return s.empty() ? std::string("an empty line") : quote(s);
    }

    void checkKey(std::size_t line, const std::vector<std::string_view>& w, std::string_view key,
                  const char* expected) const {
        if (w.empty() || w[0] != key)
            fail(line, std::string("expected ") + expected + ", got " + got(line) +
                           " (header keys are lower case: type, height, width, map)");
        if (w.size() < 2) fail(line, "\"" + std::string(key) + "\" has no value; expected " + expected);
        if (w.size() > 2)
            fail(line, "unexpected " + quote(w[2]) + " after \"" + std::string(key) + " " + shown(w[1]) + "\"");
    }

    std::string parseType() const {
        const char* expected = "\"type <word>\", e.g. \"type octile\"";
        const auto w = words(1, expected);
        checkKey(1, w, "type", expected);
        return std::string(w[1]);
    }

    int parseDimension(std::size_t line, const char* key) const {
        const std::string expected = std::string("\"") + key + " <positive integer>\"";
        const auto w = words(line, expected.c_str());
        checkKey(line, w, key, expected.c_str());
        const std::string_view v = w[1];
        const bool negative = v.size() > 1 && v[0] == '-';
        const std::string_view digits = negative ? v.substr(1) : v;
        for (char c : digits)
            if (c < '0' || c > '9') fail(line, std::string(key) + " " + quote(v) + " is not a whole number");
        if (negative) fail(line, std::string(key) + " " + shown(v) + " is negative; it must be positive");
        std::size_t first = digits.find_first_not_of('0');
        if (first == std::string_view::npos) fail(line, std::string(key) + " " + shown(v) + " must be positive");
        const std::string_view significant = digits.substr(first);
        std::uint64_t value = 0;
        const std::string tooLarge =
            std::string(key) + " " + shown(v) + " is too large (at most " + std::to_string(GridGraph::kMaxCells) + ")";
        if (significant.size() > 12) fail(line, tooLarge);
        for (char c : significant) value = value * 10 + static_cast<std::uint64_t>(c - '0');
        if (value > GridGraph::kMaxCells) fail(line, tooLarge);
        return static_cast<int>(value);
    }

    void parseMapKeyword() const {
        const auto w = words(4, "\"map\"");
        if (w.size() != 1 || w[0] != "map") fail(4, "expected \"map\", got " + got(4));
    }

    std::vector<std::string> parseRows(int width, int height) const {
        std::vector<std::string> rows;
        rows.reserve(static_cast<std::size_t>(height));
        const std::size_t firstRowLine = 5;
        for (int y = 0; y < height; ++y) {
            const std::size_t line = firstRowLine + static_cast<std::size_t>(y);
            if (line > lines_.size() || restIsEmpty(line))
                fail(std::min(line, lines_.size() + 1), "too few map rows: the file ends after " + std::to_string(y) +
                                                            " of the " + std::to_string(height) +
                                                            " rows that \"height " + std::to_string(height) +
                                                            "\" announces (truncated file?)");
            const std::string_view row = lines_[line - 1];
            if (row.size() != static_cast<std::size_t>(width))
                fail(line, "map row y=" + std::to_string(y) + " has " + std::to_string(row.size()) +
                               " characters, expected " + std::to_string(width) + " (the width)");
            rows.emplace_back(row);
        }
        for (std::size_t line = firstRowLine + static_cast<std::size_t>(height); line <= lines_.size(); ++line)
            if (!lines_[line - 1].empty())
                fail(line, "too many map rows: " + quote(lines_[line - 1]) + " follows the " + std::to_string(height) +
                               " rows that \"height " + std::to_string(height) + "\" announces");
        return rows;
    }

    /// True when line @p line and all after it are empty (trailing empty lines).
    bool restIsEmpty(std::size_t line) const {
        for (std::size_t l = line; l <= lines_.size(); ++l)
            if (!lines_[l - 1].empty()) return false;
        return true;
    }

    const std::string& text_;
    const std::string& name_;
    std::vector<std::string_view> lines_;
};

}  // namespace

MovingAiMap::MovingAiMap(std::string name, std::string type, std::vector<std::string> rows, GridGraph grid)
    : name_(std::move(name)), type_(std::move(type)), rows_(std::move(rows)), grid_(std::move(grid)) {}

MovingAiMap MovingAiMap::parse(const std::string& text, const std::string& name) {
    ParsedMap p = Parser(text, name).run();
    GridGraph grid(p.width, p.height);
    for (int y = 0; y < p.height; ++y) {
        const std::string& row = p.rows[static_cast<std::size_t>(y)];
        for (int x = 0; x < p.width; ++x)
            if (!passableChar(row[static_cast<std::size_t>(x)])) grid.setBlocked(grid.id(x, y));
    }
    return MovingAiMap(name, std::move(p.type), std::move(p.rows), std::move(grid));
}

MovingAiMap MovingAiMap::load(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) throw InputError(path + ": cannot open map file: no such file");
    if (fs::is_directory(status)) throw InputError(path + ": cannot open map file: it is a directory");
    // A FIFO without a writer blocks at open, /dev/zero or a pipe never ends: only regular files.
    if (!fs::is_regular_file(status))
        throw InputError(path + ": cannot open map file: not a regular file (a FIFO, device or socket)");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxFileBytes)
        throw InputError(path + ": file of " + std::to_string(size) + " bytes is too large for a map of at most " +
                         std::to_string(GridGraph::kMaxCells) + " cells");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open map file: " + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(path + ": read error: " + std::strerror(errno));
    return parse(buffer.str(), path);
}

MovingAiMap MovingAiMap::fromGrid(const GridGraph& grid, const std::string& type) {
    if (grid.cutEdgeCount() != 0)
        throw std::invalid_argument("MovingAiMap::fromGrid: the grid has " + std::to_string(grid.cutEdgeCount()) +
                                    " cut edges, which a Moving AI map cannot hold");
    bool word = !type.empty();
    for (char c : type) word = word && c > ' ' && c < 0x7F;
    if (!word) throw std::invalid_argument("MovingAiMap::fromGrid: type " + quote(type) + " is not a single word");
    std::vector<std::string> rows(static_cast<std::size_t>(grid.height()),
                                  std::string(static_cast<std::size_t>(grid.width()), '.'));
    for (int y = 0; y < grid.height(); ++y)
        for (int x = 0; x < grid.width(); ++x)
            if (grid.blocked(grid.id(x, y))) rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '@';
    return MovingAiMap("(generated)", type, std::move(rows), grid);
}

std::string MovingAiMap::text() const {
    std::ostringstream out;
    write(out);
    return out.str();
}

void MovingAiMap::write(std::ostream& out) const {
    out << "type " << type_ << "\nheight " << height() << "\nwidth " << width() << "\nmap\n";
    for (const std::string& row : rows_) out << row << '\n';
}

void MovingAiMap::save(const std::string& path) const {
    writeFileAtomically(path + ": cannot write map file", path, text());
}

GridGraph readMovingAiMap(const std::string& path) {
    return MovingAiMap::load(path).grid();
}

void writeMovingAiMap(const GridGraph& grid, const std::string& path, const std::string& type) {
    MovingAiMap::fromGrid(grid, type).save(path);
}

}  // namespace sensorplan
