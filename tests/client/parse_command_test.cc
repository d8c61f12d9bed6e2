// `sherlock parse`: the canonical form, --json, and errors with line, column and a caret.

#include "client/cli/parse_command.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace sherlock::cli {
namespace {

struct Outcome {
  int exit_code;
  std::string out;
  std::string err;
};

Outcome RunParse(const std::string& text, bool json = false) {
  std::ostringstream out;
  std::ostringstream err;
  const int exit_code = RunParseCommand(text, json, out, err);
  return {exit_code, out.str(), err.str()};
}

TEST(ParseCommandTest, PrintsTheCanonicalForm) {
  const Outcome run =
      RunParse("(detect ( an object ( (type 'Handle') (part-of (an object ( type 'Drawer')) ))))");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out,
            "(detect (an object (type \"Handle\") (part-of (an object (type \"Drawer\")))))\n");
  EXPECT_EQ(run.err, "");
}

TEST(ParseCommandTest, PrintsTasksWithTheirCommand) {
  const Outcome run = RunParse("(track (an object (type `Spatula`) command `start`))");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, "(track (detect (an object (type \"Spatula\"))) (command start))\n");
}

TEST(ParseCommandTest, ErrorHasLineColumnAndACaret) {
  const Outcome run = RunParse("(inspect (#uid :pose,:obj-part)");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "sherlock parse: line 1, column 32: found end of query, expected ')' to close the '(' "
            "at line 1, column 1\n"
            "  (inspect (#uid :pose,:obj-part)\n"
            "                                 ^\n");
}

TEST(ParseCommandTest, CaretIsOnTheErrorsLineAndKeepsTabsAndWideCharacters) {
  const Outcome run = RunParse("(detect (a cup\n\t(label 'Müsli') (colour red blue)))");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "sherlock parse: line 2, column 30: found 'blue', expected ')' after the value of "
            "'colour'\n"
            "  \t(label 'Müsli') (colour red blue)))\n"
            "  \t                            ^\n");
}

TEST(ParseCommandTest, UnknownVerbIsAnError) {
  const Outcome run = RunParse("(detekt (an object))", /*json=*/true);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "sherlock parse: line 1, column 2: found 'detekt', expected a verb: detect, inspect, "
            "track, scan or count\n"
            "  (detekt (an object))\n"
            "   ^\n");
}

TEST(ParseCommandTest, LongLinesShowAWindowAroundTheColumn) {
  const std::string text = "(detect (a cup" + std::string(200, ' ') + "(color red blue)))";
  const Outcome run = RunParse(text);
  EXPECT_EQ(run.exit_code, 1);
  const std::string expected_line = "  ..." + std::string(39, ' ') + "(color red blue)))";
  EXPECT_EQ(run.err,
            "sherlock parse: line 1, column 226: found 'blue', expected ')' after the value "
            "of 'color'\n" +
                expected_line + "\n  " + std::string(53, ' ') + "^\n");
}

TEST(ParseCommandTest, JsonOfADetect) {
  const Outcome run = RunParse(
      "(detect (an object (shape round) (location (a location (on (a table (category "
      "table-top#3))))) (not (color red)) (capacity (>= 2 l)) (width (between 2 5 cm)) (contains "
      "nothing) (pose (1 #o 'x'))))",
      /*json=*/true);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, R"({
  "description": {
    "attributes": [
      {
        "name": "shape",
        "negated": false,
        "value": {
          "symbol": "round"
        }
      },
      {
        "name": "location",
        "negated": false,
        "value": {
          "description": {
            "attributes": [
              {
                "name": "location",
                "negated": false,
                "value": {
                  "relation": {
                    "kind": "on",
                    "target": {
                      "description": {
                        "attributes": [
                          {
                            "name": "category",
                            "negated": false,
                            "value": {
                              "symbol": "table-top#3"
                            }
                          }
                        ],
                        "determiner": "a",
                        "type": "table"
                      }
                    }
                  }
                }
              }
            ],
            "determiner": "a",
            "type": "location"
          }
        }
      },
      {
        "name": "color",
        "negated": true,
        "value": {
          "symbol": "red"
        }
      },
      {
        "name": "capacity",
        "negated": false,
        "value": {
          "comparison": {
            "bound": {
              "unit": "l",
              "value": 2.0
            },
            "op": ">="
          }
        }
      },
      {
        "name": "width",
        "negated": false,
        "value": {
          "range": {
            "high": {
              "unit": "cm",
              "value": 5.0
            },
            "low": {
              "unit": "cm",
              "value": 2.0
            }
          }
        }
      },
      {
        "name": "contains",
        "negated": false,
        "value": {
          "nothing": null
        }
      },
      {
        "name": "pose",
        "negated": false,
        "value": {
          "list": [
            {
              "number": {
                "value": 1.0
              }
            },
            {
              "object_id": "o"
            },
            {
              "string": "x"
            }
          ]
        }
      }
    ],
    "determiner": "a",
    "type": "object"
  },
  "verb": "detect"
}
)");
}

TEST(ParseCommandTest, JsonOfAnInspect) {
  const Outcome run = RunParse("(inspect #obj_id :pose :grasp-points)", /*json=*/true);
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, R"({
  "keywords": [
    "pose",
    "grasp-points"
  ],
  "object_id": "obj_id",
  "verb": "inspect"
}
)");
}

TEST(ParseCommandTest, JsonOfTasks) {
  const Outcome start = RunParse(
      "(scan (for object (detect ( an object ( (type 'Shelf') (command 'start') )))))", true);
  ASSERT_EQ(start.exit_code, 0);
  EXPECT_EQ(start.out, R"({
  "command": "start",
  "query_id": null,
  "target": {
    "attributes": [
      {
        "name": "type",
        "negated": false,
        "value": {
          "string": "Shelf"
        }
      }
    ],
    "determiner": "a",
    "type": "object"
  },
  "verb": "scan"
}
)");
  const Outcome stop = RunParse("(track (query-id 18446744073709551615) (command stop))", true);
  ASSERT_EQ(stop.exit_code, 0);
  EXPECT_EQ(stop.out, R"({
  "command": "stop",
  "query_id": 18446744073709551615,
  "target": null,
  "verb": "track"
}
)");
  const Outcome count = RunParse("(count (a cup (category \"drawer 3\")))", true);
  ASSERT_EQ(count.exit_code, 0);
  EXPECT_NE(count.out.find("\"command\": null"), std::string::npos);
}

}  // namespace
}  // namespace sherlock::cli
