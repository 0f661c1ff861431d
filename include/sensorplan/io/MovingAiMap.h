#pragma once
/// @file Moving AI grid map files (movingai.com benchmark format): reading, validating, writing.
#include <iosfwd>
#include <string>
#include <vector>

#include "sensorplan/graph/GridGraph.h"

namespace sensorplan {

/// A grid map in the Moving AI benchmark format, the thesis's ch. 7 test beds:
///
///     type octile
///     height H
///     width W
///     map
///     <H rows of exactly W characters>
///
/// `.`, `G` and `S` are passable; every other printable ASCII character (`@`, `T`, `W`, ...) is
/// blocked. Lines may end in LF or CRLF; empty lines may follow the last row. Nothing else is
/// accepted: every deviation throws InputError naming the file, the line and the offending value.
/// The characters are kept beside the GridGraph so messages can say what a cell holds.
class MovingAiMap {
  public:
    /// Reads and validates @p path.
    /// @throws InputError "PATH:LINE: message" for a missing, unreadable or malformed file.
    static MovingAiMap load(const std::string& path);

    /// Parses map text; @p name stands for the file in messages.
    /// @throws InputError "NAME:LINE: message" for malformed text.
    static MovingAiMap parse(const std::string& text, const std::string& name);

    /// A map of @p grid's cells: `@` for blocked cells, `.` for free ones.
    /// @throws std::invalid_argument when @p grid has cut edges (the format cannot hold them) or
    ///         @p type is not a single printable word.
    static MovingAiMap fromGrid(const GridGraph& grid, const std::string& type = "octile");

    /// True for the characters the format treats as passable (`.`, `G`, `S`).
    static bool passableChar(char c) { return c == '.' || c == 'G' || c == 'S'; }

    const std::string& name() const { return name_; }
    const std::string& type() const { return type_; }
    int width() const { return grid_.width(); }
    int height() const { return grid_.height(); }
    /// The character of cell (x, y). @pre grid().inside(x, y)
    char cell(int x, int y) const { return rows_[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]; }
    /// The true world: blocked cells set, no cut edges.
    const GridGraph& grid() const { return grid_; }

    /// The file text (header and rows, LF line endings).
    std::string text() const;
    void write(std::ostream& out) const;
    /// @throws InputError when @p path cannot be written.
    void save(const std::string& path) const;

  private:
    MovingAiMap(std::string name, std::string type, std::vector<std::string> rows, GridGraph grid);
    std::string name_;
    std::string type_;
    std::vector<std::string> rows_;
    GridGraph grid_;
};

/// Convenience: the true grid of the Moving AI map at @p path.
/// @throws InputError as MovingAiMap::load.
GridGraph readMovingAiMap(const std::string& path);

/// Convenience: writes @p grid to @p path (`@` blocked, `.` free).
/// @throws std::invalid_argument as MovingAiMap::fromGrid, InputError when @p path cannot be written.
void writeMovingAiMap(const GridGraph& grid, const std::string& path, const std::string& type = "octile");

}  // namespace sensorplan
