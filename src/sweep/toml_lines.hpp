// Line-level view of a TOML file: which table each line belongs to, and the
// line's text without its comment.
//
// A sweep file is a scene file plus a [sweep] table. The scene parser must see
// the scene part with its own line numbers (so its messages name the right
// line), so the [sweep] table's lines are blanked rather than cut out; and two
// sweep files are "the same sweep" when they differ only in comments and blank
// lines. Both need to know where tables start, which a plain line match gets
// wrong inside multi-line strings and arrays: this scanner tracks strings,
// comments and bracket depth the way TOML does.
#pragma once

#include <string>
#include <vector>

namespace gp::sweep {

struct TomlLine {
  std::string text;         // the line as written (no newline)
  std::string significant;  // without its comment and trailing blanks ("" for blank/comment-only lines)
  std::string table;        // the table the line belongs to ("" = root); a header line belongs to its table
  bool header = false;      // a [table] or [[array]] header line
};

std::vector<TomlLine> scan_toml_lines(const std::string& text);

// True for "sweep" and its sub-tables ("sweep.physics").
bool in_table(const std::string& table, const std::string& name);

}  // namespace gp::sweep
