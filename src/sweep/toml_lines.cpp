#include "sweep/toml_lines.hpp"

#include <cctype>

namespace gp::sweep {

namespace {

// The header's table name with blanks and quotes dropped: [ "sweep" . physics ] → sweep.physics.
std::string header_name(const std::string& line, std::size_t open) {
  std::size_t i = open;
  while (i < line.size() && line[i] == '[') ++i;
  std::string name;
  char quote = 0;
  for (; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
      else name += c;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == ']') {
      break;
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      name += c;
    }
  }
  return name;
}

std::string rstrip(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

}  // namespace

bool in_table(const std::string& table, const std::string& name) {
  return table == name || table.rfind(name + ".", 0) == 0;
}

std::vector<TomlLine> scan_toml_lines(const std::string& text) {
  enum class In { Code, Basic, Literal, MlBasic, MlLiteral };
  std::vector<TomlLine> out;
  In state = In::Code;
  int depth = 0;  // open [ and { of a value (arrays may span lines)
  std::string table;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    TomlLine L;
    L.text = line;
    // A header can only start a line that starts a statement.
    const std::size_t first = line.find_first_not_of(" \t");
    if (state == In::Code && depth == 0 && first != std::string::npos && line[first] == '[') {
      L.header = true;
      table = header_name(line, first);
    }
    std::string sig;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (state == In::Code && c == '#') break;  // a comment runs to the end of the line
      sig += c;
      auto at = [&](const char* three) { return line.compare(i, 3, three) == 0; };
      switch (state) {
        case In::Code:
          if (!L.header) {
            if (c == '[' || c == '{') ++depth;
            else if ((c == ']' || c == '}') && depth > 0) --depth;
          }
          if (c == '"') {
            if (at("\"\"\"")) sig += "\"\"", i += 2, state = In::MlBasic;
            else state = In::Basic;
          } else if (c == '\'') {
            if (at("\'\'\'")) sig += "''", i += 2, state = In::MlLiteral;
            else state = In::Literal;
          }
          break;
        case In::Basic:
          if (c == '\\' && i + 1 < line.size()) sig += line[++i];
          else if (c == '"') state = In::Code;
          break;
        case In::Literal:
          if (c == '\'') state = In::Code;
          break;
        case In::MlBasic:
          if (c == '\\' && i + 1 < line.size()) sig += line[++i];
          else if (at("\"\"\"")) sig += "\"\"", i += 2, state = In::Code;
          break;
        case In::MlLiteral:
          if (at("\'\'\'")) sig += "''", i += 2, state = In::Code;
          break;
      }
    }
    // A single-line string cannot continue past its line (toml11 reports it); start afresh.
    if (state == In::Basic || state == In::Literal) state = In::Code;
    L.significant = (state == In::MlBasic || state == In::MlLiteral) ? sig : rstrip(sig);
    L.table = table;
    out.push_back(std::move(L));
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

}  // namespace gp::sweep
