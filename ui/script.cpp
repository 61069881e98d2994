#include "script.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace gp::ui {

const char* compare_op_name(CompareOp op) {
  switch (op) {
    case CompareOp::Greater: return ">";
    case CompareOp::GreaterEq: return ">=";
    case CompareOp::Less: return "<";
    case CompareOp::LessEq: return "<=";
    case CompareOp::Equal: return "==";
    case CompareOp::NotEqual: return "!=";
    case CompareOp::Contains: return "contains";
  }
  return "?";
}

namespace {

struct Token {
  std::string text;
  bool quoted = false;
};

// Splits a line into words and "quoted strings" (\" and \\ escape inside
// quotes); an unquoted # starts a comment.
std::vector<Token> tokenize(const std::string& line, std::string& error) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    const char ch = line[i];
    if (ch == ' ' || ch == '\t' || ch == '\r') {
      ++i;
      continue;
    }
    if (ch == '#') break;
    Token t;
    if (ch == '"') {
      t.quoted = true;
      ++i;
      bool closed = false;
      while (i < line.size()) {
        char c = line[i++];
        if (c == '\\' && i < line.size()) {
          t.text += line[i++];
        } else if (c == '"') {
          closed = true;
          break;
        } else {
          t.text += c;
        }
      }
      if (!closed) {
        error = "unterminated quoted string";
        return {};
      }
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') t.text += line[i++];
    }
    out.push_back(std::move(t));
  }
  return out;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* end = nullptr;
  errno = 0;
  double x = std::strtod(b, &end);
  if (end == b || *end != '\0' || errno == ERANGE || !std::isfinite(x)) return false;
  out = x;
  return true;
}

bool parse_op(const std::string& s, CompareOp& op) {
  static const std::pair<const char*, CompareOp> ops[] = {
      {">", CompareOp::Greater}, {">=", CompareOp::GreaterEq}, {"<", CompareOp::Less},
      {"<=", CompareOp::LessEq}, {"==", CompareOp::Equal},     {"!=", CompareOp::NotEqual},
      {"contains", CompareOp::Contains}};
  for (auto& [name, o] : ops)
    if (s == name) {
      op = o;
      return true;
    }
  return false;
}

}  // namespace

std::string script_location(const Script& s, const Action& a, const std::string& reason) {
  return fmt::format("{}:{}: {}", s.file, a.line, reason);
}

Script parse_script(const std::string& text, const std::string& file) {
  Script script;
  script.file = file;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    auto fail = [&](const std::string& why) { throw ScriptError(fmt::format("{}:{}: {}", file, lineno, why)); };
    std::string err;
    auto tok = tokenize(line, err);
    if (!err.empty()) fail(err);
    if (tok.empty()) continue;

    Action a;
    a.line = lineno;
    const std::string& cmd = tok[0].text;
    auto want = [&](std::size_t n, const char* usage) {
      if (tok.size() != n) fail(fmt::format("'{}' takes {} argument{}: {}", cmd, n - 1, n == 2 ? "" : "s", usage));
    };
    auto want_label = [&](std::size_t i) {
      if (!tok[i].quoted) fail(fmt::format("widget labels are quoted: {} \"{}\"", cmd, tok[i].text));
      if (tok[i].text.empty()) fail("empty widget label");
      return tok[i].text;
    };
    if (tok[0].quoted) fail(fmt::format("expected an action, got a quoted string \"{}\"", cmd));

    if (cmd == "select") {
      want(3, "select \"WIDGET\" \"ITEM\"");
      a.kind = ActionKind::Select;
      a.label = want_label(1);
      if (!tok[2].quoted) fail(fmt::format("the item is quoted: select \"{}\" \"{}\"", a.label, tok[2].text));
      a.value = tok[2].text;
    } else if (cmd == "set") {
      want(3, "set \"WIDGET\" VALUE");
      a.kind = ActionKind::Set;
      a.label = want_label(1);
      a.value = tok[2].text;
      a.value_is_number = !tok[2].quoted && parse_number(a.value, a.number);
      if (!tok[2].quoted && !a.value_is_number) fail(fmt::format("'{}' is not a number (quote text values)", a.value));
    } else if (cmd == "click") {
      want(2, "click \"WIDGET\"");
      a.kind = ActionKind::Click;
      a.label = want_label(1);
    } else if (cmd == "frames") {
      want(2, "frames N");
      double n = 0;
      if (!parse_number(tok[1].text, n) || n != std::floor(n) || n < 0 || n > 1e7)
        fail(fmt::format("frame count must be a whole number in [0, 1e7] (got '{}')", tok[1].text));
      a.kind = ActionKind::Frames;
      a.frames = int(n);
    } else if (cmd == "screenshot") {
      want(2, "screenshot FILE.png");
      a.kind = ActionKind::Screenshot;
      a.value = tok[1].text;
      if (a.value.size() < 5 || a.value.substr(a.value.size() - 4) != ".png")
        fail(fmt::format("screenshot files end in .png (got '{}')", a.value));
    } else if (cmd == "record") {
      if (tok.size() >= 2 && tok[1].text == "start") {
        want(3, "record start FILE.mp4");
        a.kind = ActionKind::RecordStart;
        a.value = tok[2].text;
        if (a.value.size() < 5 || a.value.substr(a.value.size() - 4) != ".mp4")
          fail(fmt::format("movies end in .mp4 (got '{}')", a.value));
      } else if (tok.size() >= 2 && tok[1].text == "stop") {
        want(2, "record stop");
        a.kind = ActionKind::RecordStop;
      } else {
        fail("use 'record start FILE.mp4' or 'record stop'");
      }
    } else if (cmd == "expect") {
      // expect "LABEL" OP VALUE [+- TOL]
      if (tok.size() != 4 && tok.size() != 6)
        fail("usage: expect \"LABEL\" OP VALUE [+- TOLERANCE], OP one of > >= < <= == != contains");
      a.kind = ActionKind::Expect;
      a.label = want_label(1);
      if (tok[2].quoted || !parse_op(tok[2].text, a.op))
        fail(fmt::format("unknown comparison '{}' (use > >= < <= == != contains)", tok[2].text));
      a.value = tok[3].text;
      a.value_is_number = !tok[3].quoted && parse_number(a.value, a.number);
      if (!tok[3].quoted && !a.value_is_number) fail(fmt::format("'{}' is not a number (quote text values)", a.value));
      const bool ordering = a.op != CompareOp::Equal && a.op != CompareOp::NotEqual && a.op != CompareOp::Contains;
      if (ordering && !a.value_is_number) fail(fmt::format("'{}' compares numbers, got text \"{}\"", tok[2].text, a.value));
      if (a.op == CompareOp::Contains && a.value_is_number) fail("'contains' compares text: quote the value");
      if (tok.size() == 6) {
        if (tok[4].text != "+-" && tok[4].text != "±") fail(fmt::format("expected '+-' before the tolerance, got '{}'", tok[4].text));
        if (!(a.op == CompareOp::Equal || a.op == CompareOp::NotEqual) || !a.value_is_number)
          fail("a tolerance only goes with == or != on a number");
        if (!parse_number(tok[5].text, a.tolerance) || a.tolerance < 0)
          fail(fmt::format("tolerance must be a number ≥ 0 (got '{}')", tok[5].text));
      }
    } else {
      fail(fmt::format("unknown action '{}' (select, set, click, frames, screenshot, record, expect)", cmd));
    }
    script.actions.push_back(std::move(a));
  }
  return script;
}

Script load_script(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(fmt::format("{}: cannot read script: {}", path, std::strerror(errno)));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_script(ss.str(), path);
}

std::string check_expectation(const Action& a, const Readout& actual) {
  const std::string want = fmt::format("{} {}{}", compare_op_name(a.op), a.value_is_number ? a.value : "\"" + a.value + "\"",
                                       a.tolerance >= 0 ? fmt::format(" +- {}", a.tolerance) : "");
  auto failed = [&] { return fmt::format("\"{}\" is {}, expected {}", a.label, actual.text, want); };

  if (a.op == CompareOp::Contains) return actual.text.find(a.value) != std::string::npos ? "" : failed();
  if (!a.value_is_number) {
    // Text comparison (== / !=) against the shown value.
    const bool eq = actual.text == a.value;
    return (a.op == CompareOp::Equal ? eq : !eq) ? "" : failed();
  }
  if (!actual.is_number) return fmt::format("\"{}\" is {} (not a number), expected {}", a.label, actual.text, want);
  const double x = actual.number, y = a.number;
  if (!std::isfinite(x)) return failed();
  const double tol = a.tolerance >= 0 ? a.tolerance : 1e-9 * std::max(1.0, std::fabs(y));
  bool ok = false;
  switch (a.op) {
    case CompareOp::Greater: ok = x > y; break;
    case CompareOp::GreaterEq: ok = x >= y; break;
    case CompareOp::Less: ok = x < y; break;
    case CompareOp::LessEq: ok = x <= y; break;
    case CompareOp::Equal: ok = std::fabs(x - y) <= tol; break;
    case CompareOp::NotEqual: ok = std::fabs(x - y) > tol; break;
    case CompareOp::Contains: break;
  }
  return ok ? "" : failed();
}

}  // namespace gp::ui
