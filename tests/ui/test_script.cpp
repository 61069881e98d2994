// The script parser and the expectation checks, without any GL.
#include <catch2/catch.hpp>

#include "script.hpp"

using namespace gp::ui;

TEST_CASE("script: every action parses", "[ui][script]") {
  const std::string text =
      "# a comment\n"
      "\n"
      "select \"Column type\" \"2D with voids\"\n"
      "set \"v_impact\" 0.5   # trailing comment\n"
      "set \"H\" \"600\"\n"
      "click \"Run\"\n"
      "frames 120\n"
      "screenshot panel.png\n"
      "record start out.mp4\n"
      "record stop\n"
      "expect \"front depth\" > 200\n"
      "expect \"v_impact\" == 0.5 +- 1e-6\n"
      "expect \"error\" contains \"column.width\"\n"
      "expect \"column type\" == \"2D with voids\"\n";
  Script s = parse_script(text, "t.gpscript");
  REQUIRE(s.actions.size() == 12);
  CHECK(s.actions[0].kind == ActionKind::Select);
  CHECK(s.actions[0].label == "Column type");
  CHECK(s.actions[0].value == "2D with voids");
  CHECK(s.actions[0].line == 3);
  CHECK(s.actions[1].kind == ActionKind::Set);
  CHECK(s.actions[1].value_is_number);
  CHECK(s.actions[1].number == 0.5);
  CHECK(s.actions[2].value == "600");
  CHECK_FALSE(s.actions[2].value_is_number);
  CHECK(s.actions[3].kind == ActionKind::Click);
  CHECK(s.actions[4].frames == 120);
  CHECK(s.actions[5].value == "panel.png");
  CHECK(s.actions[6].kind == ActionKind::RecordStart);
  CHECK(s.actions[7].kind == ActionKind::RecordStop);
  CHECK(s.actions[8].op == CompareOp::Greater);
  CHECK(s.actions[8].number == 200);
  CHECK(s.actions[9].tolerance == 1e-6);
  CHECK(s.actions[10].op == CompareOp::Contains);
  CHECK(s.actions[11].value == "2D with voids");
  CHECK(s.actions[11].line == 14);
}

TEST_CASE("script: malformed lines name file and line", "[ui][script]") {
  auto fails_with = [](const std::string& text, const std::string& what) {
    try {
      parse_script(text, "bad.gpscript");
    } catch (const ScriptError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(what) != std::string::npos);
      return;
    }
    FAIL("no error for: " << text);
  };
  fails_with("frames 1\nlaunch \"Run\"\n", "bad.gpscript:2: unknown action 'launch'");
  fails_with("click Run\n", "bad.gpscript:1: widget labels are quoted");
  fails_with("click \"Run\n", "bad.gpscript:1: unterminated quoted string");
  fails_with("\n\nframes 2.5\n", "bad.gpscript:3: frame count");
  fails_with("set \"v_impact\" fast\n", "bad.gpscript:1: 'fast' is not a number");
  fails_with("expect \"c\" >> 3\n", "unknown comparison '>>'");
  fails_with("expect \"c\" > \"fast\"\n", "compares numbers");
  fails_with("expect \"c\" > 3 +- 1\n", "a tolerance only goes with == or !=");
  fails_with("screenshot shot.jpg\n", "end in .png");
  fails_with("record begin x.mp4\n", "record start FILE.mp4");
  fails_with("select \"Column type\"\n", "'select' takes 2 arguments");
}

TEST_CASE("script: expectations compare numbers and text", "[ui][script]") {
  auto expect = [](const std::string& line) { return parse_script(line, "e").actions.at(0); };
  Readout depth{true, 250.0, "250"};
  CHECK(check_expectation(expect("expect \"front depth\" > 200"), depth) == "");
  CHECK(check_expectation(expect("expect \"front depth\" < 200"), depth) ==
        "\"front depth\" is 250, expected < 200");
  CHECK(check_expectation(expect("expect \"front depth\" == 250.5 +- 1"), depth) == "");
  CHECK(check_expectation(expect("expect \"front depth\" == 250.5"), depth) != "");
  CHECK(check_expectation(expect("expect \"front depth\" != 250"), depth) != "");
  Readout nan{true, std::nan(""), "n/a"};
  CHECK(check_expectation(expect("expect \"c\" > 0"), nan) != "");
  CHECK(check_expectation(expect("expect \"c\" < 1e300"), nan) != "");

  Readout type{false, 0, "2D with voids"};
  CHECK(check_expectation(expect("expect \"column type\" == \"2D with voids\""), type) == "");
  CHECK(check_expectation(expect("expect \"column type\" contains \"voids\""), type) == "");
  CHECK(check_expectation(expect("expect \"column type\" == \"2D pristine\""), type) != "");
  CHECK(check_expectation(expect("expect \"column type\" > 3"), type).find("not a number") != std::string::npos);
  Readout empty{false, 0, ""};
  CHECK(check_expectation(expect("expect \"error\" == \"\""), empty) == "");
}
