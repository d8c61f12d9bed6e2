// The queries of the RoboSherlock paper (reference/robosherlock-paper.tex), sections 3 and 5, with
// the meaning each must have. Line breaks follow the paper's typesetting.

#include "engine/query/builder.h"
#include "tests/engine/query/examples.h"

namespace sherlock::query::testing {

using namespace build;  // NOLINT(google-build-using-namespace): the tables read like the language

const std::vector<ValidExample>& PaperExamples() {
  static const auto* const kExamples = new std::vector<ValidExample>{
      // Section 3: "a flat object that has the color black and is located in a specific drawer".
      {"paper_s3_flat_black_in_drawer",
       "(detect (an object\n (shape flat) (color black)\n"
       " (location in (a container (category drawer#3)))))",
       Detect(An("object", {Attr("shape", Sym("flat")), Attr("color", Sym("black")),
                            Located(RelationKind::kIn,
                                    A("container", {Attr("category", Sym("drawer#3"))}))})),
       "(detect (an object (shape flat) (color black) (location in (a container (category "
       "drawer#3)))))"},
      // Section 3: "... and examine it for its pose and grasp points".
      {"paper_s3_inspect_pose_grasp_points", "(inspect #obj_id :pose :grasp-points)",
       Inspect("obj_id", {"pose", "grasp-points"}), "(inspect #obj_id :pose :grasp-points)"},
      // Section 3: "track an object of a certain type"; the bare `command` pair is the task's.
      {"paper_s3_track_spatula", "(track (an object (type `Spatula`)\n command `start`))",
       Task(Verb::kTrack, An("object", {Attr("type", Str("Spatula"))}), TaskCommand::kStart),
       "(track (detect (an object (type \"Spatula\"))) (command start))"},
      // Section 3: "we can describe a red spoon as (an object (category spoon) (color red))".
      {"paper_s3_red_spoon", "(detect (an object (category spoon) (color red)))",
       Detect(An("object", {Attr("category", Sym("spoon")), Attr("color", Sym("red"))})),
       "(detect (an object (category spoon) (color red)))"},
      // Section 3: the form of a detection task, with <det> = the.
      {"paper_s3_detect_form", "(detect (the object\n (attr1 val1)\n (attrn valn)))",
       Detect(The("object", {Attr("attr1", Sym("val1")), Attr("attrn", Sym("valn"))})),
       "(detect (the object (attr1 val1) (attrn valn)))"},
      // Section 3: the form of an examine task.
      {"paper_s3_inspect_form", "(inspect #uid\n :attr1 :attr2 :attrn)",
       Inspect("uid", {"attr1", "attr2", "attrn"}), "(inspect #uid :attr1 :attr2 :attrn)"},
      // Section 3: the form of a compound task: <det> <type> before the nested detect.
      {"paper_s3_compound_form",
       "(track a object (\n detect (a object\n (attr1 val1)\n"
       " (attrn valn))))",
       Task(Verb::kTrack, A("object", {Attr("attr1", Sym("val1")), Attr("attrn", Sym("valn"))})),
       "(track (detect (an object (attr1 val1) (attrn valn))))"},
      // Section 3: query (1), "an empty container that is able to hold at least 2 liters".
      {"paper_s3_empty_container_2l",
       "(detect (a container (capacity (>= 2 l)) (contains nothing)))",
       Detect(A("container", {Attr("capacity", Compare(ComparisonOp::kGreaterEqual, 2, "l")),
                              Attr("contains", None())})),
       "(detect (a container (capacity (>= 2l)) (contains nothing)))"},
      // Section 3: query (2), "the turning knob on the oven" whose id is oven-01, then its pose.
      {"paper_s3_knob_of_oven", "(detect (the knob (part-of #oven-01)))",
       Detect(The("knob", {Attr("part-of", Id("oven-01"))})),
       "(detect (the knob (part-of #oven-01)))"},
      {"paper_s3_knob_pose", "(inspect #knob_1 :pose)", Inspect("knob_1", {"pose"}),
       "(inspect #knob_1 :pose)"},
      // Section 5: "all black objects that are round and are located on a counter top". The paper
      // drops two closing parentheses.
      {"paper_s5_round_black_on_table_top",
       "(detect (an object (shape round)\n (color black)\n (location (a location (\n"
       " on (a table (category table-top#3)))))))",
       Detect(An(
           "object",
           {Attr("shape", Sym("round")), Attr("color", Sym("black")),
            Attr("location",
                 A("location", {Located(RelationKind::kOn,
                                        A("table", {Attr("category", Sym("table-top#3"))}))}))})),
       "(detect (an object (shape round) (color black) (location (a location (location on (a "
       "table (category table-top#3)))))))"},
      // Section 5, task 1: the handle of a drawer; the attributes sit in a stray group.
      {"paper_s5_drawer_handle",
       "(detect ( an object (\n(type 'Handle')\n(part-of (an object\n( type 'Drawer'))\n))))",
       Detect(An("object", {Attr("type", Str("Handle")),
                            Attr("part-of", An("object", {Attr("type", Str("Drawer"))}))})),
       "(detect (an object (type \"Handle\") (part-of (an object (type \"Drawer\")))))"},
      // Section 5, task 1: the paper drops the last parenthesis.
      {"paper_s5_inspect_pose_obj_part", "(inspect (#uid :pose,:obj-part))",
       Inspect("uid", {"pose", "obj-part"}), "(inspect #uid :pose :obj-part)"},
      // Section 5, task 1: three queries for the green cereal box. The first and the last drop a
      // closing parenthesis in the paper.
      {"paper_s5_green_box", "(detect ( an object(\n(shape box) (color green))))",
       Detect(An("object", {Attr("shape", Sym("box")), Attr("color", Sym("green"))})),
       "(detect (an object (shape box) (color green)))"},
      {"paper_s5_knusper_honig", "(detect ( an object(\n(class 'KnusperHonig'))))",
       Detect(An("object", {Attr("class", Str("KnusperHonig"))})),
       "(detect (an object (class \"KnusperHonig\")))"},
      {"paper_s5_food", "(detect ( an object(\n(type 'Food'))))",
       Detect(An("object", {Attr("type", Str("Food"))})), "(detect (an object (type \"Food\")))"},
      // Section 5, task 2: "the bottle with acid in it" and "the Erlenmeyer flask on the heater
      // that can hold 500ml of liquid".
      {"paper_s5_bottle_with_acid", "(detect (the bottle (contains (a liquid (type 'Acid')))))",
       Detect(The("bottle", {Attr("contains", A("liquid", {Attr("type", Str("Acid"))}))})),
       "(detect (the bottle (contains (a liquid (type \"Acid\")))))"},
      {"paper_s5_erlenmeyer_on_heater",
       "(detect (the object (type 'ErlenmeyerFlask') (location on (a heater)) (capacity (>= "
       "500ml))))",
       Detect(The("object",
                  {Attr("type", Str("ErlenmeyerFlask")), Located(RelationKind::kOn, A("heater")),
                   Attr("capacity", Compare(ComparisonOp::kGreaterEqual, 500, "ml"))})),
       "(detect (the object (type \"ErlenmeyerFlask\") (location on (a heater)) (capacity (>= "
       "500ml))))"},
      // Section 5, task 3: scan for shelves; the paper drops the last parenthesis. The command in
      // the nested detect's description is the task's.
      {"paper_s5_scan_shelf",
       "(scan (for object\n(detect ( an object (\n(type 'Shelf')\n(command 'start')\n)))))",
       Task(Verb::kScan, An("object", {Attr("type", Str("Shelf"))}), TaskCommand::kStart),
       "(scan (detect (an object (type \"Shelf\"))) (command start))"},
      // ... and the same description with (command 'stop') ends that task.
      {"paper_s5_scan_shelf_stop",
       "(scan (for object\n(detect ( an object (\n(type 'Shelf')\n(command 'stop')\n)))))",
       Task(Verb::kScan, An("object", {Attr("type", Str("Shelf"))}), TaskCommand::kStop),
       "(scan (detect (an object (type \"Shelf\"))) (command stop))"},
      // Section 5, task 3: count the objects of a product type at a pose.
      {"paper_s5_count_product",
       "(count (object\n(detect  ( an object (\n(type 'ANXXXX')\n(pose (x y z qx qy qz qw)) \n"
       "(width 0.05)\n)))))",
       Task(Verb::kCount,
            An("object", {Attr("type", Str("ANXXXX")),
                          Attr("pose", ListOf({Sym("x"), Sym("y"), Sym("z"), Sym("qx"), Sym("qy"),
                                               Sym("qz"), Sym("qw")})),
                          Attr("width", Num(0.05))})),
       "(count (detect (an object (type \"ANXXXX\") (pose (x y z qx qy qz qw)) (width 0.05))))"},
  };
  return *kExamples;
}

}  // namespace sherlock::query::testing
