#include "engine/query/printer.h"

#include <array>
#include <charconv>
#include <type_traits>

#include "engine/query/keywords.h"
#include "engine/query/lexer.h"
#include "engine/query/limits.h"

namespace sherlock::query {
namespace {

bool StartsWithVowel(std::string_view word) {
  if (word.empty()) return false;
  switch (word.front()) {
    case 'a':
    case 'e':
    case 'i':
    case 'o':
    case 'u':
    case 'A':
    case 'E':
    case 'I':
    case 'O':
    case 'U':
      return true;
    default:
      return false;
  }
}

// Writes the canonical text and tracks the nesting of parentheses while doing so.
class Printer {
 public:
  void Write(const Query& query);
  void Write(const Description& description);
  void Write(const Attribute& attribute);
  void Write(const Value& value);

  internal::CanonicalForm Take() { return std::move(form_); }

 private:
  void Open() {
    form_.text += '(';
    if (++depth_ > form_.max_depth) form_.max_depth = depth_;
    if (depth_ > kMaxNestingDepth && !form_.over_depth_at) form_.over_depth_at = at_;
  }
  void Close() {
    form_.text += ')';
    --depth_;
  }
  void Space() { form_.text += ' '; }
  void Text(std::string_view text) { form_.text += text; }
  void Quoted(std::string_view text);
  void Name(std::string_view name);  // bare if it reads back as one symbol, else quoted
  void Write(const Number& number);
  void WriteInline(const Value& value);  // an attribute's value: relations without parentheses
  void At(SourcePosition position) {
    if (position.line > 0) at_ = position;
  }

  internal::CanonicalForm form_;
  int depth_ = 0;
  SourcePosition at_{1, 1};
};

void Printer::Quoted(std::string_view text) {
  form_.text += '"';
  for (char c : text) {
    if (c == '"' || c == '\\') form_.text += '\\';
    form_.text += c;
  }
  form_.text += '"';
}

void Printer::Name(std::string_view name) {
  if (internal::IsPlainSymbol(name)) {
    Text(name);
  } else {
    Quoted(name);
  }
}

void Printer::Write(const Number& number) {
  std::array<char, 32> buffer;  // the shortest form of a double has at most 24 characters
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), number.value);
  Text(std::string_view(buffer.data(), static_cast<std::size_t>(result.ptr - buffer.data())));
  Text(number.unit);
}

void Printer::Write(const Query& query) {
  Open();
  Text(VerbName(query.verb()));
  if (const auto* detect = std::get_if<DetectQuery>(&query.body)) {
    Space();
    Write(detect->description);
  } else if (const auto* inspect = std::get_if<InspectQuery>(&query.body)) {
    Text(" #");
    Text(inspect->object_id);
    for (const Keyword& keyword : inspect->keywords) {
      Text(" :");
      Text(keyword.name);
    }
  } else {
    const auto& task = std::get<TaskQuery>(query.body);
    if (task.target) {
      Space();
      At(task.target->position);
      Open();
      Text("detect ");
      Write(*task.target);
      Close();
    }
    if (task.query_id) {
      Text(" ");
      Open();
      Text("query-id ");
      Text(std::to_string(*task.query_id));
      Close();
    }
    if (task.command != TaskCommand::kNone) {
      Space();
      Open();
      Text("command ");
      Text(TaskCommandName(task.command));
      Close();
    }
  }
  Close();
}

void Printer::Write(const Description& description) {
  const SourcePosition outer = at_;
  At(description.position);
  Open();
  if (description.determiner == Determiner::kDefinite) {
    Text("the ");
  } else {
    Text(StartsWithVowel(description.type) ? "an " : "a ");
  }
  Name(description.type);
  for (const Attribute& attribute : description.attributes) {
    Space();
    Write(attribute);
  }
  Close();
  at_ = outer;
}

void Printer::Write(const Attribute& attribute) {
  const SourcePosition outer = at_;
  At(attribute.position);
  if (attribute.negated) {
    Open();
    Text("not ");
  }
  Open();
  Text(attribute.name);
  Space();
  WriteInline(attribute.value);
  Close();
  if (attribute.negated) Close();
  at_ = outer;
}

void Printer::WriteInline(const Value& value) {
  if (const auto* relation = std::get_if<Relation>(&value.node)) {
    Text(RelationName(relation->kind));
    Space();
    Write(*relation->target);
  } else {
    Write(value);
  }
}

void Printer::Write(const Value& value) {
  std::visit(
      [this, &value](const auto& node) {
        using T = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<T, Symbol>) {
          Text(node.name);
        } else if constexpr (std::is_same_v<T, String>) {
          Quoted(node.text);
        } else if constexpr (std::is_same_v<T, Number>) {
          Write(node);
        } else if constexpr (std::is_same_v<T, ObjectId>) {
          Text("#");
          Text(node.id);
        } else if constexpr (std::is_same_v<T, Nothing>) {
          Text(kNothingWord);
        } else if constexpr (std::is_same_v<T, Category>) {
          Open();
          Text("category ");
          Name(node.name);
          Close();
        } else if constexpr (std::is_same_v<T, List>) {
          Open();
          for (std::size_t i = 0; i < node.items.size(); ++i) {
            if (i > 0) Space();
            Write(node.items[i]);
          }
          Close();
        } else if constexpr (std::is_same_v<T, Comparison>) {
          Open();
          Text(ComparisonOpName(node.op));
          Space();
          Write(node.bound);
          Close();
        } else if constexpr (std::is_same_v<T, Range>) {
          Open();
          Text("between ");
          Write(node.low);
          Space();
          Write(node.high);
          Close();
        } else if constexpr (std::is_same_v<T, Relation>) {
          Open();
          WriteInline(value);
          Close();
        } else {
          static_assert(std::is_same_v<T, Box<Description>>);
          Write(*node);
        }
      },
      value.node);
}

template <typename Node>
std::string PrintNode(const Node& node) {
  Printer printer;
  printer.Write(node);
  return printer.Take().text;
}

}  // namespace

std::string Print(const Query& query) { return PrintNode(query); }
std::string Print(const Description& description) { return PrintNode(description); }
std::string Print(const Attribute& attribute) { return PrintNode(attribute); }
std::string Print(const Value& value) { return PrintNode(value); }

std::ostream& operator<<(std::ostream& os, const Query& query) { return os << Print(query); }
std::ostream& operator<<(std::ostream& os, const Description& description) {
  return os << Print(description);
}
std::ostream& operator<<(std::ostream& os, const Attribute& attribute) {
  return os << Print(attribute);
}
std::ostream& operator<<(std::ostream& os, const Value& value) { return os << Print(value); }

namespace internal {

CanonicalForm PrintCanonical(const Query& query) {
  Printer printer;
  printer.Write(query);
  return printer.Take();
}

}  // namespace internal
}  // namespace sherlock::query
