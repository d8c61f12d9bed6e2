#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

// The parsed form of a query in Sherlock's query language (docs/query-language.md).
// Every node is a value type: copyable, comparable with ==, safe to use from several threads as
// long as none of them modifies it. Source positions are kept for error messages only and are not
// part of a node's meaning: == ignores them, so parse(print(q)) == q.

namespace sherlock::query {

/// Where a node starts in the query text: 1-based line and column (columns count UTF-8 code
/// points). {0, 0} for nodes built in code.
struct SourcePosition {
  int line = 0;
  int column = 0;
};

/// A heap-allocated T with value semantics, for the recursive parts of the tree: copies are deep
/// and == compares the pointed-to values. A moved-from Box may only be assigned or destroyed.
template <typename T>
class Box {
 public:
  Box(T value)
      : ptr_(std::make_unique<T>(std::move(value))) {}  // NOLINT(google-explicit-constructor)
  Box(const Box& other) : ptr_(std::make_unique<T>(*other.ptr_)) {}
  Box(Box&& other) noexcept = default;
  Box& operator=(const Box& other) {
    if (this != &other) ptr_ = std::make_unique<T>(*other.ptr_);
    return *this;
  }
  Box& operator=(Box&& other) noexcept = default;
  ~Box() = default;

  const T& operator*() const { return *ptr_; }
  T& operator*() { return *ptr_; }
  const T* operator->() const { return ptr_.get(); }
  T* operator->() { return ptr_.get(); }

  friend bool operator==(const Box& a, const Box& b) { return *a.ptr_ == *b.ptr_; }

 private:
  std::unique_ptr<T> ptr_;
};

/// An unquoted atom used as a value: `round`, `drawer#3`, `knowrob:Cup`.
struct Symbol {
  std::string name;
  friend bool operator==(const Symbol&, const Symbol&) = default;
};

/// A quoted string, written 'x', `x` or "x"; `text` is the decoded content (never empty).
struct String {
  std::string text;
  friend bool operator==(const String&, const String&) = default;
};

/// A number with an optional unit: `0.05`, `2l`, `500ml`, `(5 cm)`. `unit` is a canonical unit
/// symbol from units.h, or empty for a plain number.
struct Number {
  double value = 0;
  std::string unit;
  friend bool operator==(const Number&, const Number&) = default;
};

/// A reference to an object of the belief state: `#obj_id` (the id an answer carries), stored
/// without the `#`.
struct ObjectId {
  std::string id;
  friend bool operator==(const ObjectId&, const ObjectId&) = default;
};

/// The value `nothing`: emptiness, as in (contains nothing).
struct Nothing {
  friend bool operator==(const Nothing&, const Nothing&) = default;
};

/// A region of the semantic map chosen by its category: (category table-top#3).
struct Category {
  std::string name;
  friend bool operator==(const Category&, const Category&) = default;
};

enum class ComparisonOp { kLess, kLessEqual, kGreater, kGreaterEqual };

/// A bound on a number: (>= 2 l), (< 5cm).
struct Comparison {
  ComparisonOp op = ComparisonOp::kGreaterEqual;
  Number bound;
  friend bool operator==(const Comparison&, const Comparison&) = default;
};

/// An inclusive interval: (between 2cm 5cm). REQUIRES: low <= high, in the same dimension.
struct Range {
  Number low;
  Number high;
  friend bool operator==(const Range&, const Range&) = default;
};

enum class RelationKind { kIn, kOn, kNear, kInFrontOf, kBehind, kLeftOf, kRightOf, kUnder };

struct Value;
struct Description;

/// A parenthesized list of values: (x y z qx qy qz qw).
struct List {
  std::vector<Value> items;
};
bool operator==(const List& a, const List& b);

/// A spatial relation to a reference: `on (a table (category table-top#3))`. The target is a
/// Description, an ObjectId, a Category, or a region of the semantic map named by a Symbol or a
/// String.
struct Relation {
  RelationKind kind = RelationKind::kOn;
  Box<Value> target;
};
bool operator==(const Relation& a, const Relation& b);

/// The value of an attribute, or an element of a list.
struct Value {
  using Node = std::variant<Symbol, String, Number, ObjectId, Nothing, Category, List, Comparison,
                            Range, Relation, Box<Description>>;

  Value(Symbol v) : node(std::move(v)) {}      // NOLINT(google-explicit-constructor)
  Value(String v) : node(std::move(v)) {}      // NOLINT(google-explicit-constructor)
  Value(Number v) : node(std::move(v)) {}      // NOLINT(google-explicit-constructor)
  Value(ObjectId v) : node(std::move(v)) {}    // NOLINT(google-explicit-constructor)
  Value(Nothing v) : node(v) {}                // NOLINT(google-explicit-constructor)
  Value(Category v) : node(std::move(v)) {}    // NOLINT(google-explicit-constructor)
  Value(List v) : node(std::move(v)) {}        // NOLINT(google-explicit-constructor)
  Value(Comparison v) : node(std::move(v)) {}  // NOLINT(google-explicit-constructor)
  Value(Range v) : node(std::move(v)) {}       // NOLINT(google-explicit-constructor)
  Value(Relation v) : node(std::move(v)) {}    // NOLINT(google-explicit-constructor)
  Value(Description v);                        // NOLINT(google-explicit-constructor)

  /// True if the value holds a T (use Description for a nested description).
  template <typename T>
  bool Is() const {
    return std::holds_alternative<T>(node);
  }
  /// The T the value holds. REQUIRES: Is<T>() (a programmer error otherwise: throws).
  template <typename T>
  const T& As() const {
    return std::get<T>(node);
  }
  /// The nested description, or nullptr if the value is not one.
  const Description* description() const;

  Node node;
};
bool operator==(const Value& a, const Value& b);

/// One attribute of a description: (color red), (not (color red)), (location on (a table)).
struct Attribute {
  std::string name;
  Value value;
  bool negated = false;
  SourcePosition position;  // of the attribute's name
};
bool operator==(const Attribute& a, const Attribute& b);

/// a / an (any matching object) or the (exactly one is expected).
enum class Determiner { kIndefinite, kDefinite };

/// An object description: (an object (shape round) (color black)).
struct Description {
  Determiner determiner = Determiner::kIndefinite;
  /// object, object-part, scene, location, or a class name such as Cup.
  std::string type;
  std::vector<Attribute> attributes;
  SourcePosition position;  // of the opening parenthesis

  /// The first attribute called `name` that is not negated, or nullptr.
  const Attribute* Find(std::string_view name) const;
};
bool operator==(const Description& a, const Description& b);

enum class Verb { kDetect, kInspect, kTrack, kScan, kCount };

/// (detect <description>): find the objects that match.
struct DetectQuery {
  Description description;
  friend bool operator==(const DetectQuery&, const DetectQuery&) = default;
};

/// An attribute to examine, written `:pose`; stored without the colon.
struct Keyword {
  std::string name;
  SourcePosition position;
};
bool operator==(const Keyword& a, const Keyword& b);

/// (inspect #uid :pose :grasp-points): examine one known object.
struct InspectQuery {
  std::string object_id;  // without the '#'
  std::vector<Keyword> keywords;
  friend bool operator==(const InspectQuery&, const InspectQuery&) = default;
};

/// kNone: no (command ...) was given; kStart begins a continuous task, kStop ends one.
enum class TaskCommand { kNone, kStart, kStop };

/// (track|scan|count (detect <description>) (command start)): a continuous task over the objects
/// a nested detect finds. A parsed task has either a target or (only with kStop) a query id.
struct TaskQuery {
  Verb verb = Verb::kTrack;  // kTrack, kScan or kCount
  std::optional<Description> target;
  TaskCommand command = TaskCommand::kNone;
  /// The `query_id` of the wire Query that started the task, to stop it by id.
  std::optional<std::uint64_t> query_id;
  friend bool operator==(const TaskQuery&, const TaskQuery&) = default;
};

/// A whole query.
struct Query {
  std::variant<DetectQuery, InspectQuery, TaskQuery> body;

  Verb verb() const;
  friend bool operator==(const Query&, const Query&) = default;
};

}  // namespace sherlock::query
