// Texts that must not parse, with their exact messages. The first five are the paper's queries as
// typeset, where it drops closing parentheses; PaperExamples() has them balanced.

#include <string>

#include "tests/engine/query/examples.h"

namespace sherlock::query::testing {

namespace {

std::string Repeat(std::string_view text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

}  // namespace

const std::vector<ErrorExample>& ErrorExamples() {
  static const auto* const kExamples = new std::vector<ErrorExample>{
      {"paper_typeset_s5_round_black_on_table_top",
       "(detect (an object (shape round)\n (color black)\n (location (a location (\n on (a table "
       "(category table-top#3)))))",
       "line 4, column 40: found end of query, expected an attribute such as (color red), or ')' "
       "to close the '(' at line 1, column 9"},
      {"paper_typeset_s5_inspect_pose_obj_part", "(inspect (#uid :pose,:obj-part)",
       "line 1, column 32: found end of query, expected ')' to close the '(' at line 1, column 1"},
      {"paper_typeset_s5_green_box", "(detect ( an object(\n(shape box) (color green)))",
       "line 2, column 28: found end of query, expected ')' to close the '(' at line 1, column 1"},
      {"paper_typeset_s5_food", "(detect ( an object(\n(type 'Food')))",
       "line 2, column 16: found end of query, expected ')' to close the '(' at line 1, column 1"},
      {"paper_typeset_s5_scan_shelf",
       "(scan (for object\n(detect ( an object (\n(type 'Shelf')\n(command 'start')\n))))",
       "line 5, column 5: found end of query, expected ')' to close the '(' at line 1, column 1"},
      {"empty_text", "", "line 1, column 1: found end of query, expected '(' to start a query"},
      {"only_whitespace", "  \n  ",
       "line 2, column 3: found end of query, expected '(' to start a query"},
      {"no_parenthesis", "detect (an object)",
       "line 1, column 1: found 'detect', expected '(' to start a query"},
      {"unknown_verb", "(detekt (an object))",
       "line 1, column 2: found 'detekt', expected a verb: detect, inspect, track, scan or count"},
      {"verb_capitalized", "(Detect (an object))",
       "line 1, column 2: found 'Detect', expected a verb: detect, inspect, track, scan or count"},
      {"verb_missing", "()",
       "line 1, column 2: found ')', expected a verb: detect, inspect, track, scan or count"},
      {"unknown_determiner", "(detect (some object))",
       "line 1, column 10: found 'some', expected a determiner: a, an or the"},
      {"determiner_missing", "(detect (object (color red)))",
       "line 1, column 10: found 'object', expected a determiner: a, an or the"},
      {"type_missing", "(detect (an (color red)))",
       "line 1, column 13: found '(', expected a type: object, object-part, scene, location or a "
       "class name"},
      {"description_missing", "(detect)",
       "line 1, column 8: found ')', expected '(' to start a description such as (an object)"},
      {"description_not_parenthesized", "(detect an object)",
       "line 1, column 9: found 'an', expected '(' to start a description such as (an object)"},
      {"two_descriptions", "(detect (a cup) (a plate))",
       "line 1, column 17: found '(', expected ')' to close the '(' at line 1, column 1"},
      {"trailing_text", "(detect (a cup)) (detect (a plate))",
       "line 1, column 18: found '(', expected end of query after its closing ')'"},
      {"extra_close", "(detect (a cup)))",
       "line 1, column 17: found ')', expected end of query after its closing ')'"},
      {"attribute_not_a_symbol", "(detect (a cup ('color' red)))",
       "line 1, column 17: found the string 'color', expected an attribute name such as color"},
      {"attribute_name_missing", "(detect (a cup ()))",
       "line 1, column 17: found ')', expected an attribute name such as color"},
      {"attribute_keyword", "(detect (a cup :pose))",
       "line 1, column 16: found ':pose', expected an attribute such as (color red), or ')' to "
       "close the '(' at line 1, column 9"},
      {"value_missing", "(detect (a cup (color)))",
       "line 1, column 22: found ')', expected a value for 'color'"},
      {"two_values", "(detect (a cup (color red blue)))",
       "line 1, column 27: found 'blue', expected ')' after the value of 'color'"},
      {"value_keyword", "(detect (a cup (color :red)))",
       "line 1, column 23: found ':red', expected a value for 'color'"},
      {"value_empty_list", "(detect (a cup (pose ())))",
       "line 1, column 23: found ')', expected a value inside the parentheses"},
      {"list_unclosed", "(detect (a cup (pose (1 2 3",
       "line 1, column 28: found end of query, expected a value, or ')' to close the '(' at line "
       "1, column 22"},
      {"malformed_number_unit", "(detect (a cup (width 5xyz)))",
       "line 1, column 23: found '5xyz', expected a number with a known unit (m, cm, mm, l, ml, "
       "cl, dl, kg, g, deg, rad, s, ms)"},
      {"malformed_number_dot", "(detect (a cup (width 5.)))",
       "line 1, column 23: found '5.', expected a number such as 0.05, 2l or 5cm"},
      {"malformed_number_symbol", "(detect (a cup (model 3d-model)))",
       "line 1, column 23: found '3d-model', expected a number such as 0.05, 2l or 5cm"},
      {"number_out_of_range", "(detect (a cup (width 1e999)))",
       "line 1, column 23: found '1e999', expected a number that fits in a double"},
      {"unterminated_string", "(detect (a cup (type 'Cup)))",
       "line 1, column 29: found end of query, expected the closing ' of the string that starts at "
       "line 1, column 22"},
      {"string_across_lines", "(detect (a cup (type \"Cup\n\")))",
       "line 1, column 26: found end of line, expected the closing \" of the string that starts at "
       "line 1, column 22"},
      {"empty_string", "(detect (a cup (type '')))",
       "line 1, column 22: found an empty string, expected text between the quotes"},
      {"bad_escape", "(detect (a cup (type 'C\\nup')))",
       "line 1, column 24: found '\\' before 'n', expected one of \\\\ \\' \\\" \\` (a backslash "
       "escapes only these)"},
      {"control_character",
       "(detect (a cup (type 'C\x01"
       "up')))",
       "line 1, column 24: found control character 0x01, expected printable text or the closing ' "
       "of the string that starts at line 1, column 22"},
      {"invalid_utf8",
       "(detect (a cup (type 'C\xff"
       "up')))",
       "line 1, column 24: found byte 0xFF, expected UTF-8 text"},
      {"unexpected_character", "(detect (a cup (color @red)))",
       "line 1, column 23: found '@', expected a symbol, a number, a string, a :keyword, an #id or "
       "a parenthesis"},
      {"unexpected_non_ascii", "(detect (a cup (color rød)))",
       "line 1, column 24: found 'ø', expected a symbol, a number, a string, a :keyword, an #id or "
       "a parenthesis"},
      {"equals_not_an_operator", "(detect (a cup (width (= 5 cm))))",
       "line 1, column 24: found '=', expected a symbol, a number, a string, a :keyword, an #id or "
       "a parenthesis"},
      {"comparison_without_number", "(detect (a cup (width (>= wide))))",
       "line 1, column 27: found 'wide', expected a number after '>='"},
      {"comparison_two_numbers", "(detect (a cup (width (>= 2 3))))",
       "line 1, column 29: found '3', expected ')' to close the '(' at line 1, column 23"},
      {"between_one_bound", "(detect (a cup (width (between 2cm))))",
       "line 1, column 35: found ')', expected an upper bound, a number such as 5cm"},
      {"between_reversed", "(detect (a cup (width (between 5cm 2cm))))",
       "line 1, column 36: found '2cm', expected an upper bound no smaller than the lower bound "
       "'5cm'"},
      {"between_dimensions", "(detect (a cup (width (between 2cm 1l))))",
       "line 1, column 36: found '1l', expected an upper bound in the unit dimension of the lower "
       "bound '2cm'"},
      {"between_upper_without_unit", "(detect (a cup (width (between 2cm 5))))",
       "line 1, column 36: found '5', expected an upper bound in the unit dimension of the lower "
       "bound '2cm'"},
      {"between_as_attribute", "(detect (a cup (between 2 5)))",
       "line 1, column 27: found '5', expected ')' after the value of 'between'"},
      {"not_without_attribute", "(detect (a cup (not)))",
       "line 1, column 20: found ')', expected an attribute to negate, such as (not (color red))"},
      {"not_of_value", "(detect (a cup (not red)))",
       "line 1, column 21: found 'red', expected an attribute to negate, such as (not (color "
       "red))"},
      {"not_not", "(detect (a cup (not (not (color red)))))",
       "line 1, column 22: found 'not', expected an attribute: a negation cannot be negated"},
      {"not_inside_value", "(detect (a cup (color (not red))))",
       "line 1, column 24: found 'not', expected a value: a negation applies to a whole attribute, "
       "as in (not (color red))"},
      {"not_two_attributes", "(detect (a cup (not (color red) (shape round))))",
       "line 1, column 33: found '(', expected ')' after the negated attribute"},
      {"relation_without_target", "(detect (a cup (on)))",
       "line 1, column 19: found ')', expected a target for 'on': a description, a region name, "
       "(category ...) or #id"},
      {"relation_bad_target", "(detect (a cup (location (on 5))))",
       "line 1, column 30: found '5', expected a target for 'on': a description, a region name, "
       "(category ...) or #id"},
      {"relation_two_targets", "(detect (a cup (location (on (a table) (a tray)))))",
       "line 1, column 40: found '(', expected ')' after the relation's target"},
      {"category_without_name", "(detect (a cup (location on (category))))",
       "line 1, column 38: found ')', expected a category name such as table-top#3"},
      {"category_two_names", "(detect (a cup (location on (category a b))))",
       "line 1, column 41: found 'b', expected ')' to close the '(' at line 1, column 29"},
      {"command_in_detect", "(detect (an object (command start)))",
       "line 1, column 21: found 'command', expected an attribute: command is only valid in track, "
       "scan and count"},
      {"command_nested", "(track (a cup (part-of (a tray (command start)))))",
       "line 1, column 33: found 'command', expected an attribute: command belongs to the task, "
       "not to a nested description"},
      {"command_unknown", "(track (a cup (command go)))",
       "line 1, column 24: found 'go', expected start or stop"},
      {"command_twice", "(track (a cup (command start)) (command start))",
       "line 1, column 33: found 'command', expected one command per task (the first is at line 1, "
       "column 16)"},
      {"command_negated", "(track (a cup (not (command start))))",
       "line 1, column 21: found 'command', expected an attribute: a command cannot be negated"},
      {"inspect_without_id", "(inspect :pose)",
       "line 1, column 10: found ':pose', expected an object id such as #obj_id"},
      {"inspect_symbol_id", "(inspect obj_1 :pose)",
       "line 1, column 10: found 'obj_1', expected an object id such as #obj_id"},
      {"inspect_without_keywords", "(inspect #obj_1)",
       "line 1, column 16: found ')', expected a :keyword such as :pose"},
      {"inspect_comma_first", "(inspect #obj_1, :pose)",
       "line 1, column 16: found ',', expected a :keyword such as :pose"},
      {"inspect_trailing_comma", "(inspect #obj_1 :pose,)",
       "line 1, column 23: found ')', expected a :keyword after ','"},
      {"inspect_double_comma", "(inspect #obj_1 :pose,,:shape)",
       "line 1, column 23: found ',', expected a :keyword after ','"},
      {"inspect_duplicate_keyword", "(inspect #obj_1 :pose :pose)",
       "line 1, column 23: found ':pose', expected each :keyword once"},
      {"inspect_symbol_attribute", "(inspect #obj_1 :pose shape)",
       "line 1, column 23: found 'shape', expected a :keyword, or ')' to close the '(' at line 1, "
       "column 1"},
      {"inspect_group_unclosed", "(inspect (#obj_1 :pose)",
       "line 1, column 24: found end of query, expected ')' to close the '(' at line 1, column 1"},
      {"keyword_without_name", "(inspect #obj_1 : pose)",
       "line 1, column 17: found ':', expected a keyword name after ':', such as :pose"},
      {"id_without_name", "(inspect # :pose)",
       "line 1, column 10: found '#', expected an object id after '#', such as #obj_id"},
      {"task_without_target", "(track)",
       "line 1, column 7: found ')', expected the task's target: a description such as (an object "
       "(type Cup)), or (detect ...)"},
      {"task_two_targets", "(track (a cup) (a plate))",
       "line 1, column 16: found '(', expected ')' to close the '(' at line 1, column 1 (a task "
       "has one target)"},
      {"task_target_and_id", "(track (a cup) (query-id 4) (command stop))",
       "line 1, column 17: found 'query-id', expected no query id with a target: a task is named "
       "by one or the other"},
      {"task_id_without_stop", "(track (query-id 4) (command start))",
       "line 1, column 9: found 'query-id', expected a query id only with (command stop): a "
       "running task is stopped by its query id"},
      {"task_id_negative", "(track (query-id -4) (command stop))",
       "line 1, column 18: found '-4', expected a query id: the query_id of the query that started "
       "the task, such as 17"},
      {"task_id_fraction", "(track (query-id 4.5) (command stop))",
       "line 1, column 18: found '4.5', expected a query id: the query_id of the query that "
       "started the task, such as 17"},
      {"task_id_too_big", "(track (query-id 18446744073709551616) (command stop))",
       "line 1, column 18: found '18446744073709551616', expected a query id: the query_id of the "
       "query that started the task, such as 17"},
      {"task_id_twice", "(track (query-id 4) (query-id 5) (command stop))",
       "line 1, column 22: found 'query-id', expected one query id per task"},
      {"task_wrapper_without_detect", "(scan (for object (a shelf)))",
       "line 1, column 19: found '(', expected (detect ...) after 'object'"},
      {"task_bare_wrapper_without_detect", "(track a object)",
       "line 1, column 16: found ')', expected (detect ...) after 'object'"},
      {"task_unclosed", "(track (a cup)",
       "line 1, column 15: found end of query, expected ')' to close the '(' at line 1, column 1"},
      // Limits (limits.h).
      {"limit_nesting_depth", "(detect " + Repeat("(", 40),
       "line 1, column 40: found '(' at nesting depth 33, expected at most 32 levels of "
       "parentheses"},
      {"limit_nesting_depth_far_beyond", Repeat("(", 8000),
       "line 1, column 33: found '(' at nesting depth 33, expected at most 32 levels of "
       "parentheses"},
      {"limit_atom_bytes", "(detect (a " + std::string(257, 'x') + "))",
       "line 1, column 12: found an atom of 257 bytes, expected at most 256 bytes"},
      {"limit_string_bytes", "(detect (a cup (label '" + std::string(257, 'x') + "')))",
       "line 1, column 23: found a string of 257 bytes, expected at most 256 bytes"},
      {"limit_object_id_bytes", "(inspect #" + std::string(65, 'x') + " :pose)",
       "line 1, column 10: found an object id of 65 bytes, expected at most 64 bytes"},
      {"limit_query_bytes", "(detect (a cup))" + std::string(8200, ' '),
       "line 1, column 8193: found more than 8192 bytes, expected at most 8192 bytes in a query"},
      {"limit_query_bytes_multiline", Repeat("\n", 8192) + "(detect (a cup))",
       "line 8193, column 1: found more than 8192 bytes, expected at most 8192 bytes in a query"},
      {"limit_canonical_bytes", "(detect (a b" + Repeat("(c d)on x", 700) + "))",
       "line 1, column 1: found a query whose canonical form has 15414 bytes, expected at most "
       "8192 bytes"},
      {"limit_canonical_depth", "(detect (a b" + Repeat(" p (a b", 16) + Repeat(")", 16) + "))",
       "line 1, column 119: found parentheses nested 34 deep in the query's canonical form, "
       "expected "
       "at most 32 levels"},
  };
  return *kExamples;
}

}  // namespace sherlock::query::testing
