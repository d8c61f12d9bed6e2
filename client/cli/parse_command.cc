#include "client/cli/parse_command.h"

#include <nlohmann/json.hpp>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "engine/query/keywords.h"
#include "engine/query/parser.h"
#include "engine/query/printer.h"
#include "engine/query/syntax_error.h"

namespace sherlock::cli {
namespace {

using Json = nlohmann::json;
namespace q = sherlock::query;

// Lines longer than this are shown as a window around the error's column.
constexpr std::size_t kShownColumns = 100;
constexpr std::size_t kColumnsBeforeCaret = 50;

Json NumberJson(const q::Number& number) {
  Json out = {{"value", number.value}};
  if (!number.unit.empty()) out["unit"] = number.unit;
  return out;
}

Json DescriptionJson(const q::Description& description);

Json ValueJson(const q::Value& value) {
  return std::visit(
      [](const auto& node) -> Json {
        using T = std::decay_t<decltype(node)>;
        if constexpr (std::is_same_v<T, q::Symbol>) {
          return {{"symbol", node.name}};
        } else if constexpr (std::is_same_v<T, q::String>) {
          return {{"string", node.text}};
        } else if constexpr (std::is_same_v<T, q::Number>) {
          return {{"number", NumberJson(node)}};
        } else if constexpr (std::is_same_v<T, q::ObjectId>) {
          return {{"object_id", node.id}};
        } else if constexpr (std::is_same_v<T, q::Nothing>) {
          return {{"nothing", nullptr}};
        } else if constexpr (std::is_same_v<T, q::Category>) {
          return {{"category", node.name}};
        } else if constexpr (std::is_same_v<T, q::List>) {
          Json items = Json::array();
          for (const q::Value& item : node.items) items.push_back(ValueJson(item));
          return {{"list", std::move(items)}};
        } else if constexpr (std::is_same_v<T, q::Comparison>) {
          return {{"comparison",
                   {{"op", q::ComparisonOpName(node.op)}, {"bound", NumberJson(node.bound)}}}};
        } else if constexpr (std::is_same_v<T, q::Range>) {
          return {{"range", {{"low", NumberJson(node.low)}, {"high", NumberJson(node.high)}}}};
        } else if constexpr (std::is_same_v<T, q::Relation>) {
          return {{"relation",
                   {{"kind", q::RelationName(node.kind)}, {"target", ValueJson(*node.target)}}}};
        } else {
          return {{"description", DescriptionJson(*node)}};
        }
      },
      value.node);
}

Json DescriptionJson(const q::Description& description) {
  Json attributes = Json::array();
  for (const q::Attribute& attribute : description.attributes) {
    attributes.push_back({{"name", attribute.name},
                          {"negated", attribute.negated},
                          {"value", ValueJson(attribute.value)}});
  }
  return {{"determiner", q::DeterminerName(description.determiner)},
          {"type", description.type},
          {"attributes", std::move(attributes)}};
}

Json QueryJson(const q::Query& query) {
  Json out = {{"verb", q::VerbName(query.verb())}};
  if (const auto* detect = std::get_if<q::DetectQuery>(&query.body)) {
    out["description"] = DescriptionJson(detect->description);
  } else if (const auto* inspect = std::get_if<q::InspectQuery>(&query.body)) {
    out["object_id"] = inspect->object_id;
    Json keywords = Json::array();
    for (const q::Keyword& keyword : inspect->keywords) keywords.push_back(keyword.name);
    out["keywords"] = std::move(keywords);
  } else {
    const auto& task = std::get<q::TaskQuery>(query.body);
    out["target"] = task.target ? DescriptionJson(*task.target) : Json(nullptr);
    out["command"] = task.command == q::TaskCommand::kNone ? Json(nullptr)
                                                           : Json(q::TaskCommandName(task.command));
    out["query_id"] = task.query_id ? Json(*task.query_id) : Json(nullptr);
  }
  return out;
}

// The code points of `line`, each as its bytes; control characters other than tab as '?'.
std::vector<std::string_view> CodePoints(std::string_view line) {
  std::vector<std::string_view> points;
  for (std::size_t i = 0; i < line.size();) {
    std::size_t n = 1;
    while (i + n < line.size() && (static_cast<unsigned char>(line[i + n]) & 0xC0) == 0x80) ++n;
    const auto byte = static_cast<unsigned char>(line[i]);
    points.push_back((byte < 0x20 && byte != '\t') || byte == 0x7F ? "?" : line.substr(i, n));
    i += n;
  }
  return points;
}

// The line of `text` at `at` and a caret under its column, each line indented by two spaces.
std::string Caret(std::string_view text, q::SourcePosition at) {
  for (int line = 1; line < at.line; ++line) {
    const std::size_t newline = text.find('\n');
    if (newline == std::string_view::npos) return "";
    text.remove_prefix(newline + 1);
  }
  std::string_view line = text.substr(0, text.find('\n'));
  if (line.ends_with('\r')) line.remove_suffix(1);
  const std::vector<std::string_view> points = CodePoints(line);
  const auto column = static_cast<std::size_t>(at.column - 1);
  const std::size_t begin = column > kColumnsBeforeCaret + 20 ? column - kColumnsBeforeCaret : 0;
  const std::size_t end = std::min(points.size(), begin + kShownColumns);
  std::string shown = "  ";
  std::string caret = "  ";
  if (begin > 0) {
    shown += "...";
    caret += "   ";
  }
  for (std::size_t i = begin; i < end; ++i) {
    shown += points[i];
    if (i < column) caret += points[i] == "\t" ? '\t' : ' ';
  }
  if (end < points.size()) shown += "...";
  return shown + "\n" + caret + "^\n";
}

}  // namespace

int RunParseCommand(const std::string& text, bool json, std::ostream& out, std::ostream& err) {
  const Result<q::Query> query = q::Parse(text);
  if (!query.ok()) {
    err << "sherlock parse: " << query.status().message() << "\n";
    if (const auto at = q::SyntaxErrorPosition(query.status())) err << Caret(text, *at);
    return 1;
  }
  if (json) {
    out << QueryJson(*query).dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  } else {
    out << q::Print(*query) << "\n";
  }
  return 0;
}

}  // namespace sherlock::cli
