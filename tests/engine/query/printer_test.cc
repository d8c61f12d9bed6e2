// The canonical printer: golden strings for trees built in code, and parse(print(q)) == q for
// seeded random trees.

#include "engine/query/printer.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <sstream>

#include "engine/query/builder.h"
#include "engine/query/parser.h"

namespace sherlock::query {
namespace {

using namespace build;  // NOLINT(google-build-using-namespace)

TEST(PrinterTest, DeterminerFollowsTheType) {
  EXPECT_EQ(Print(A("apple")), "(an apple)");
  EXPECT_EQ(Print(An("cup")), "(a cup)");
  EXPECT_EQ(Print(A("Object")), "(an Object)");
  EXPECT_EQ(Print(A("_x")), "(a _x)");
  EXPECT_EQ(Print(The("object")), "(the object)");
}

TEST(PrinterTest, NamesThatAreNotSymbolsAreQuoted) {
  EXPECT_EQ(Print(A("cereal box")), "(a \"cereal box\")");
  EXPECT_EQ(Print(A("3d")), "(a \"3d\")");
  EXPECT_EQ(Print(Cat("drawer 3")), "(category \"drawer 3\")");
  EXPECT_EQ(Print(Cat("drawer#3")), "(category drawer#3)");
}

TEST(PrinterTest, StringsAreDoubleQuotedWithEscapes) {
  EXPECT_EQ(Print(Str("Cup")), "\"Cup\"");
  EXPECT_EQ(Print(Str("a\"b\\c'd`e")), R"("a\"b\\c'd`e")");
}

TEST(PrinterTest, NumbersAreShortestAndExact) {
  EXPECT_EQ(Print(Num(0.05)), "0.05");
  EXPECT_EQ(Print(Num(2, "l")), "2l");
  EXPECT_EQ(Print(Num(-0.0)), "-0");
  EXPECT_EQ(Print(Num(1.0 / 3.0)), "0.3333333333333333");
  EXPECT_EQ(Print(Num(1e21, "m")), "1e+21m");
  EXPECT_EQ(Print(Num(5e-324)), "5e-324");
  EXPECT_EQ(Print(Num(123456789012345678.0)), "123456789012345680");
}

TEST(PrinterTest, EveryValueKind) {
  EXPECT_EQ(Print(Sym("red")), "red");
  EXPECT_EQ(Print(Id("obj_1")), "#obj_1");
  EXPECT_EQ(Print(None()), "nothing");
  EXPECT_EQ(Print(ListOf({Sym("x"), Num(1), ListOf({Str("y")})})), "(x 1 (\"y\"))");
  EXPECT_EQ(Print(Compare(ComparisonOp::kLessEqual, 5, "cm")), "(<= 5cm)");
  EXPECT_EQ(Print(Between({2, "cm"}, {5, "cm"})), "(between 2cm 5cm)");
  EXPECT_EQ(Print(Rel(RelationKind::kLeftOf, A("plate"))), "(left-of (a plate))");
}

TEST(PrinterTest, RelationsAreInlineInAttributesAndParenthesizedElsewhere) {
  EXPECT_EQ(Print(Located(RelationKind::kOn, A("table"))), "(location on (a table))");
  EXPECT_EQ(Print(ListOf({Rel(RelationKind::kOn, Sym("x"))})), "((on x))");
  EXPECT_EQ(Print(Not(Located(RelationKind::kUnder, Id("o")))), "(not (location under #o))");
}

TEST(PrinterTest, Queries) {
  EXPECT_EQ(Print(Detect(A("cup", {Attr("color", Sym("red"))}))), "(detect (a cup (color red)))");
  EXPECT_EQ(Print(Inspect("o", {"pose", "grasp-points"})), "(inspect #o :pose :grasp-points)");
  EXPECT_EQ(Print(Task(Verb::kTrack, A("cup"))), "(track (detect (a cup)))");
  EXPECT_EQ(Print(Task(Verb::kScan, A("shelf"), TaskCommand::kStart)),
            "(scan (detect (a shelf)) (command start))");
  EXPECT_EQ(Print(StopTask(Verb::kCount, 7)), "(count (query-id 7) (command stop))");
}

TEST(PrinterTest, StreamsTheCanonicalForm) {
  std::ostringstream os;
  os << Detect(A("cup")) << " " << A("cup") << " " << Attr("color", Sym("red")) << " "
     << Num(2, "l");
  EXPECT_EQ(os.str(), "(detect (a cup)) (a cup) (color red) 2l");
}

// Random well-formed trees: every shape Parse can produce, with words that are not reserved in
// the positions they take.
class RandomQueries {
 public:
  explicit RandomQueries(std::uint32_t seed) : rng_(seed) {}

  Query Next() {
    switch (Pick(6)) {
      case 0:
        return Inspect(IdText(), Keywords());
      case 1:
        return StopTask(TaskVerb(), std::uniform_int_distribution<std::uint64_t>()(rng_));
      case 2:
        return Task(TaskVerb(), MakeDescription(0),
                    static_cast<TaskCommand>(Pick(3)));  // kNone, kStart, kStop
      default:
        return Detect(MakeDescription(0));
    }
  }

 private:
  static constexpr int kMaxDepth = 5;

  int Pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool Chance(int percent) { return Pick(100) < percent; }
  template <std::size_t N>
  std::string OneOf(const std::array<std::string_view, N>& words) {
    return std::string(words[static_cast<std::size_t>(Pick(N))]);
  }

  std::string Word() {
    static constexpr std::array<std::string_view, 10> kWords = {
        "red", "round",    "Spatula", "table-top#3", "knowrob:Cup",
        "x_1", "drawer.3", "path/to", "qw",          "ANXXXX"};
    return OneOf(kWords);
  }
  std::string AttributeName() {
    static constexpr std::array<std::string_view, 9> kNames = {
        "color", "shape", "type", "pose", "width", "part-of", "contains", "location", "x-1"};
    return OneOf(kNames);
  }
  std::string Text() {
    static constexpr std::array<std::string_view, 12> kPieces = {
        "a", "Z", " ", "\t", "\"", "'", "`", "\\", "(", "\xc3\xbc", "\xe2\x98\x95", "9"};
    std::string text;
    const int n = 1 + Pick(6);
    for (int i = 0; i < n; ++i) text += OneOf(kPieces);
    return text;
  }
  std::string IdText() {
    static constexpr std::string_view kChars = "abcXYZ019_.-";
    std::string id;
    const int n = 1 + Pick(8);
    for (int i = 0; i < n; ++i) id += kChars[static_cast<std::size_t>(Pick(kChars.size()))];
    return id;
  }
  std::vector<std::string> Keywords() {
    std::vector<std::string> keywords;
    const int n = 1 + Pick(4);
    static constexpr std::string_view kChars = "az09_-";
    for (int i = 0; i < n; ++i) {
      std::string keyword = "k" + std::to_string(i);  // distinct
      for (int k = Pick(6); k > 0; --k) keyword += kChars[static_cast<std::size_t>(Pick(6))];
      keywords.push_back(std::move(keyword));
    }
    return keywords;
  }
  Verb TaskVerb() {
    static constexpr std::array<Verb, 3> kVerbs = {Verb::kTrack, Verb::kScan, Verb::kCount};
    return kVerbs[static_cast<std::size_t>(Pick(3))];
  }
  std::string Unit() {
    static constexpr std::array<std::string_view, 8> kUnits = {"",   "",   "m",   "cm",
                                                               "ml", "kg", "deg", "s"};
    return OneOf(kUnits);
  }
  double Double() {
    switch (Pick(4)) {
      case 0:
        return Pick(2001) - 1000;
      case 1:
        return std::uniform_real_distribution<double>(-10, 10)(rng_);
      case 2:
        return std::pow(10.0, Pick(600) - 300) * (Chance(50) ? 1 : -1);
      default: {
        const double d =
            std::bit_cast<double>(std::uniform_int_distribution<std::uint64_t>()(rng_));
        return std::isfinite(d) ? d : 0.5;
      }
    }
  }
  Number MakeNumber() { return Number{Double(), Unit()}; }

  Description MakeDescription(int depth) {
    Description description = Chance(30) ? The(Chance(80) ? Word() : Text()) : A(Word());
    const int n = Pick(4);
    for (int i = 0; i < n; ++i) {
      Attribute attribute = Attr(AttributeName(), MakeValue(depth + 1));
      attribute.negated = Chance(15);
      description.attributes.push_back(std::move(attribute));
    }
    return description;
  }

  Value MakeTarget(int depth) {
    switch (Pick(5)) {
      case 0:
        return Sym(Word());
      case 1:
        return Str(Text());
      case 2:
        return Id(IdText());
      case 3:
        return Cat(Chance(50) ? Word() : Text());
      default:
        return depth < kMaxDepth ? Value(MakeDescription(depth)) : Sym(Word());
    }
  }

  Value MakeValue(int depth) {
    const bool leaf = depth >= kMaxDepth;
    switch (Pick(leaf ? 6 : 11)) {
      case 0:
        return Sym(Word());
      case 1:
        return Str(Text());
      case 2:
        return MakeNumber();
      case 3:
        return Id(IdText());
      case 4:
        return None();
      case 5:
        return Cat(Chance(50) ? Word() : Text());
      case 6: {
        const Number bound = MakeNumber();
        return Comparison{static_cast<ComparisonOp>(Pick(4)), bound};
      }
      case 7: {
        Number low{Double(), Unit()};
        Number high{low.value + std::abs(Double()), low.unit};
        if (!std::isfinite(high.value) || high.value < low.value) high.value = low.value;
        return Range{low, high};
      }
      case 8:
        return Rel(static_cast<RelationKind>(Pick(8)), MakeTarget(depth + 1));
      case 9: {
        std::vector<Value> items;
        const int n = 1 + Pick(4);
        for (int i = 0; i < n; ++i) items.push_back(MakeValue(depth + 1));
        return ListOf(std::move(items));
      }
      default:
        return MakeDescription(depth);
    }
  }

  std::mt19937 rng_;
};

TEST(PrinterRoundTripTest, RandomTreesParseBackToThemselves) {
  RandomQueries queries(4);
  for (int i = 0; i < 5000; ++i) {
    const Query query = queries.Next();
    const std::string text = Print(query);
    const Result<Query> parsed = Parse(text);
    ASSERT_TRUE(parsed.ok()) << text << "\n" << parsed.status();
    ASSERT_EQ(*parsed, query) << text;
    ASSERT_EQ(Print(*parsed), text);
  }
}

}  // namespace
}  // namespace sherlock::query
