#include "engine/query/description_parser.h"

#include <utility>

#include "engine/query/keywords.h"
#include "engine/query/units.h"

namespace sherlock::query::internal {
namespace {

// A description nested in a value never holds the task's command.
constexpr CommandRule kNestedRule{nullptr,
                                  "an attribute: command belongs to the task, not to a nested "
                                  "description"};

std::string Position(const Token& token) {
  return "line " + std::to_string(token.position.line) + ", column " +
         std::to_string(token.position.column);
}

}  // namespace

bool DescriptionParser::AtDeterminer(std::size_t ahead) const {
  const Token& token = cursor_.Peek(ahead);
  return token.Is(TokenKind::kSymbol) && DeterminerFromName(token.value).has_value();
}

bool DescriptionParser::AtUnit(std::size_t ahead) const {
  const Token& token = cursor_.Peek(ahead);
  return token.Is(TokenKind::kSymbol) && FindUnit(token.value) != nullptr;
}

bool DescriptionParser::AtRelationTarget(std::size_t ahead) const {
  const Token& token = cursor_.Peek(ahead);
  switch (token.kind) {
    case TokenKind::kObjectId:
    case TokenKind::kSymbol:
    case TokenKind::kString:
      return true;
    case TokenKind::kLeftParen:
      return AtDeterminer(ahead + 1) || cursor_.Peek(ahead + 1).IsWord(kCategoryWord);
    default:
      return false;
  }
}

std::string DescriptionParser::ExpectedValue(const ValueContext& context) {
  if (context.attribute != nullptr) return "a value for '" + context.attribute->value + "'";
  return "a value, or " + TokenCursor::CloseOf(*context.list_open);
}

Result<Description> DescriptionParser::ParseDescription(const CommandRule& rule) {
  if (!cursor_.Peek().Is(TokenKind::kLeftParen)) {
    return cursor_.ErrorHere("'(' to start a description such as (an object)");
  }
  const Token& open = cursor_.Next();
  return ParseDescriptionAfterOpen(open, rule);
}

Result<Description> DescriptionParser::ParseDescriptionAfterOpen(const Token& open,
                                                                 const CommandRule& rule) {
  Description description;
  description.position = open.position;
  if (!AtDeterminer(0)) return cursor_.ErrorHere("a determiner: a, an or the");
  description.determiner = *DeterminerFromName(cursor_.Next().value);
  const Token& type = cursor_.Peek();
  if (!type.Is(TokenKind::kSymbol) && !type.Is(TokenKind::kString)) {
    return cursor_.ErrorHere("a type: object, object-part, scene, location or a class name");
  }
  description.type = cursor_.Next().value;
  SHERLOCK_RETURN_IF_ERROR(ParseItems(description, open, rule));
  return description;
}

Status DescriptionParser::ParseItems(Description& description, const Token& open,
                                     const CommandRule& rule) {
  while (true) {
    const Token& token = cursor_.Peek();
    if (token.Is(TokenKind::kRightParen)) {
      cursor_.Next();
      return Status::Ok();
    }
    if (!token.Is(TokenKind::kLeftParen) && !token.Is(TokenKind::kSymbol)) {
      return cursor_.ErrorHere("an attribute such as (color red), or " +
                               TokenCursor::CloseOf(open));
    }
    SHERLOCK_RETURN_IF_ERROR(ParseItem(description, rule));
  }
}

Status DescriptionParser::ParseItem(Description& description, const CommandRule& rule) {
  if (cursor_.Peek().Is(TokenKind::kSymbol)) {  // a bare pair: command `start`
    const Token& name = cursor_.Next();
    return ParseAttribute(description, name, /*bracketed=*/false, /*negated=*/false, rule);
  }
  const Token& open = cursor_.Next();
  if (cursor_.Peek().Is(TokenKind::kLeftParen)) {  // a stray group: ((type 'Handle') ...)
    return ParseItems(description, open, rule);
  }
  if (!cursor_.Peek().Is(TokenKind::kSymbol)) {
    return cursor_.ErrorHere("an attribute name such as color");
  }
  const Token& name = cursor_.Next();
  return ParseAttribute(description, name, /*bracketed=*/true, /*negated=*/false, rule);
}

Status DescriptionParser::ParseAttribute(Description& description, const Token& name,
                                         bool bracketed, bool negated, const CommandRule& rule) {
  const auto close = [&](auto make_expected) {
    return bracketed ? cursor_.ExpectCloseOr(make_expected) : Status::Ok();
  };
  if (name.IsWord(kNotWord)) {
    if (negated) return TokenCursor::ErrorAt(name, "an attribute: a negation cannot be negated");
    if (!cursor_.Peek().Is(TokenKind::kLeftParen) || !cursor_.Peek(1).Is(TokenKind::kSymbol)) {
      return cursor_.ErrorHere("an attribute to negate, such as (not (color red))");
    }
    cursor_.Next();
    const Token& inner = cursor_.Next();
    SHERLOCK_RETURN_IF_ERROR(
        ParseAttribute(description, inner, /*bracketed=*/true, /*negated=*/true, rule));
    return close([] { return std::string("')' after the negated attribute"); });
  }
  if (name.IsWord(kCommandWord)) {
    if (negated) return TokenCursor::ErrorAt(name, "an attribute: a command cannot be negated");
    if (rule.slot == nullptr) return TokenCursor::ErrorAt(name, rule.not_allowed);
    SHERLOCK_RETURN_IF_ERROR(ParseCommandValue(*rule.slot, name));
    return close([] { return std::string("')' after the command"); });
  }
  Attribute attribute{
      .name = name.value, .value = Nothing{}, .negated = negated, .position = name.position};
  if (const auto relation = RelationFromName(name.value)) {
    // A relation written as an item, (on X), is shorthand for (location on X).
    SHERLOCK_ASSIGN_OR_RETURN(Value target, ParseRelationTarget(name));
    attribute.name = kLocationAttribute;
    attribute.value = Relation{*relation, std::move(target)};
  } else {
    SHERLOCK_ASSIGN_OR_RETURN(attribute.value, ParseAttributeValue(name));
  }
  description.attributes.push_back(std::move(attribute));
  return close([&] { return "')' after the value of '" + name.value + "'"; });
}

Status DescriptionParser::ParseCommand(CommandSlot& slot) {
  const Token& word = cursor_.Next();
  return ParseCommandValue(slot, word);
}

Status DescriptionParser::ParseCommandValue(CommandSlot& slot, const Token& word) {
  if (slot.first != nullptr) {
    return TokenCursor::ErrorAt(
        word, "one command per task (the first is at " + Position(*slot.first) + ")");
  }
  const Token& value = cursor_.Peek();
  std::optional<TaskCommand> command;
  if (value.Is(TokenKind::kSymbol) || value.Is(TokenKind::kString)) {
    command = TaskCommandFromName(value.value);
  }
  if (!command) return cursor_.ErrorHere("start or stop");
  cursor_.Next();
  slot.command = *command;
  slot.first = &word;
  return Status::Ok();
}

Result<Value> DescriptionParser::ParseAttributeValue(const Token& name) {
  const Token& token = cursor_.Peek();
  if (token.Is(TokenKind::kSymbol) && AtRelationTarget(1)) {
    if (const auto relation = RelationFromName(token.value)) {  // (location in (a drawer))
      cursor_.Next();
      SHERLOCK_ASSIGN_OR_RETURN(Value target, ParseRelationTarget(token));
      return Value(Relation{*relation, std::move(target)});
    }
  }
  SHERLOCK_ASSIGN_OR_RETURN(Value value, ParseValue({.attribute = &name}));
  if (token.Is(TokenKind::kNumber) && token.number.unit.empty() && AtUnit(0)) {  // (width 5 cm)
    std::get<Number>(value.node).unit = FindUnit(cursor_.Next().value)->symbol;
  }
  return value;
}

Result<Value> DescriptionParser::ParseValue(const ValueContext& context) {
  const Token& token = cursor_.Peek();
  switch (token.kind) {
    case TokenKind::kSymbol:
      cursor_.Next();
      if (token.IsWord(kNothingWord)) return Value(Nothing{});
      return Value(Symbol{token.value});
    case TokenKind::kString:
      cursor_.Next();
      return Value(String{token.value});
    case TokenKind::kNumber:
      cursor_.Next();
      return Value(token.number);
    case TokenKind::kObjectId:
      cursor_.Next();
      return Value(ObjectId{token.value});
    case TokenKind::kLeftParen:
      return ParseParenthesized();
    default:
      return cursor_.ErrorHere(ExpectedValue(context));
  }
}

Result<Value> DescriptionParser::ParseParenthesized() {
  const Token& open = cursor_.Next();
  const Token& first = cursor_.Peek();
  if (first.Is(TokenKind::kRightParen)) return cursor_.ErrorHere("a value inside the parentheses");
  if (first.Is(TokenKind::kOperator)) return ParseComparison(open);
  if (first.Is(TokenKind::kSymbol)) {
    if (AtDeterminer(0)) {
      SHERLOCK_ASSIGN_OR_RETURN(Description description,
                                ParseDescriptionAfterOpen(open, kNestedRule));
      return Value(std::move(description));
    }
    if (first.IsWord(kBetweenWord)) return ParseRange(open);
    if (first.IsWord(kCategoryWord)) return ParseCategory(open);
    if (first.IsWord(kNotWord)) {
      return cursor_.ErrorHere(
          "a value: a negation applies to a whole attribute, as in (not (color red))");
    }
    const auto relation = RelationFromName(first.value);
    if (relation && !cursor_.Peek(1).Is(TokenKind::kRightParen)) {  // (location (on X))
      cursor_.Next();
      SHERLOCK_ASSIGN_OR_RETURN(Value target, ParseRelationTarget(first));
      SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectClose("')' after the relation's target"));
      return Value(Relation{*relation, std::move(target)});
    }
  }
  if (first.Is(TokenKind::kNumber) && first.number.unit.empty() && AtUnit(1) &&
      cursor_.Peek(2).Is(TokenKind::kRightParen)) {  // (2 l)
    cursor_.Next();
    Number number{first.number.value, std::string(FindUnit(cursor_.Next().value)->symbol)};
    cursor_.Next();
    return Value(std::move(number));
  }
  return ParseList(open);
}

Result<Value> DescriptionParser::ParseList(const Token& open) {
  List list;
  while (!cursor_.Peek().Is(TokenKind::kRightParen)) {
    SHERLOCK_ASSIGN_OR_RETURN(Value item, ParseValue({.list_open = &open}));
    list.items.push_back(std::move(item));
  }
  cursor_.Next();
  return Value(std::move(list));
}

Result<Value> DescriptionParser::ParseRelationTarget(const Token& relation) {
  const Token& token = cursor_.Peek();
  switch (token.kind) {
    case TokenKind::kObjectId:
      cursor_.Next();
      return Value(ObjectId{token.value});
    case TokenKind::kSymbol:  // a region of the semantic map, by name
      cursor_.Next();
      return Value(Symbol{token.value});
    case TokenKind::kString:
      cursor_.Next();
      return Value(String{token.value});
    case TokenKind::kLeftParen:
      if (AtDeterminer(1)) {
        SHERLOCK_ASSIGN_OR_RETURN(Description description, ParseDescription(kNestedRule));
        return Value(std::move(description));
      }
      if (cursor_.Peek(1).IsWord(kCategoryWord)) return ParseCategory(cursor_.Next());
      break;
    default:
      break;
  }
  return cursor_.ErrorHere("a target for '" + relation.value +
                           "': a description, a region name, (category ...) or #id");
}

Result<Value> DescriptionParser::ParseCategory(const Token& open) {
  cursor_.Next();  // the word category
  const Token& name = cursor_.Peek();
  if (!name.Is(TokenKind::kSymbol) && !name.Is(TokenKind::kString)) {
    return cursor_.ErrorHere("a category name such as table-top#3");
  }
  cursor_.Next();
  SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr([&] { return TokenCursor::CloseOf(open); }));
  return Value(Category{name.value});
}

Result<Number> DescriptionParser::ParseBound(std::string_view expected) {
  const Token& token = cursor_.Peek();
  if (!token.Is(TokenKind::kNumber)) return cursor_.ErrorHere(expected);
  cursor_.Next();
  Number number = token.number;
  if (number.unit.empty() && AtUnit(0)) number.unit = FindUnit(cursor_.Next().value)->symbol;
  return number;
}

Result<Value> DescriptionParser::ParseComparison(const Token& open) {
  const Token& op = cursor_.Next();
  SHERLOCK_ASSIGN_OR_RETURN(Number bound, ParseBound("a number after '" + op.value + "'"));
  SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr([&] { return TokenCursor::CloseOf(open); }));
  return Value(Comparison{*ComparisonOpFromName(op.value), std::move(bound)});
}

Result<Value> DescriptionParser::ParseRange(const Token& open) {
  cursor_.Next();  // the word between
  const Token& low_token = cursor_.Peek();
  SHERLOCK_ASSIGN_OR_RETURN(Number low, ParseBound("a lower bound, a number such as 2cm"));
  const Token& high_token = cursor_.Peek();
  SHERLOCK_ASSIGN_OR_RETURN(Number high, ParseBound("an upper bound, a number such as 5cm"));
  SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr([&] { return TokenCursor::CloseOf(open); }));
  if (low.unit.empty()) low.unit = high.unit;  // (between 2 5 cm) is (between 2cm 5cm)
  if (DimensionOf(low) != DimensionOf(high)) {
    return TokenCursor::ErrorAt(
        high_token,
        "an upper bound in the unit dimension of the lower bound " + QuoteForError(low_token.text));
  }
  if (InBaseUnit(low) > InBaseUnit(high)) {
    return TokenCursor::ErrorAt(high_token, "an upper bound no smaller than the lower bound " +
                                                QuoteForError(low_token.text));
  }
  return Value(Range{std::move(low), std::move(high)});
}

}  // namespace sherlock::query::internal
