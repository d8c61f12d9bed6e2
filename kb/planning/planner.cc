#include "kb/planning/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "engine/annotator/makes_hypotheses.h"
#include "engine/cas/views.h"
#include "engine/query/keywords.h"
#include "engine/query/printer.h"
#include "kb/planning/attribute_bindings.h"
#include "kb/planning/count_region.h"
#include "kb/planning/expert_rules.h"

namespace sherlock::kb {
namespace {

// What has to be perceived: an annotation type or a view, maybe one value of its domain.
struct Need {
  std::string type;
  bool is_view = false;
  std::string attribute;  // query attribute, for value reasoning; empty for prerequisites
  std::string value;      // empty: any value
  std::string reason;
  bool hard = true;  // soft needs (from class expansion) become notes when they cannot be met
};

bool IsSensorView(const std::string& view) { return view == kRgbView || view == kDepthView; }

std::string Join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

}  // namespace

// The state of one planning run.
class PlanBuilder {
 public:
  PlanBuilder(const Planner& planner, const BelievedObjects* beliefs)
      : p_(planner), beliefs_(beliefs), rules_(ExpertRules(planner.kb_, planner.registry_)) {}

  Status Start(const PipelineSpec& continuous) {
    for (const StepSpec& step : continuous.steps) {
      const AnnotatorDescriptor* d = p_.registry_.Find(step.annotator);
      if (d == nullptr) {
        return NotFound("continuous pipeline '" + continuous.name + "': no annotator '" +
                        step.annotator + "'");
      }
      SHERLOCK_RETURN_IF_ERROR(CheckCapabilities(*d, "in the continuous pipeline"));
      if (Planned(d->name)) continue;
      order_.push_back({d, "continuous pipeline", true});
      plan_.continuous_steps.push_back(step);
    }
    return Status::Ok();
  }

  Status Description(const query::Description& description, const std::string& context) {
    for (const query::Attribute& attribute : description.attributes) {
      if (!attribute.negated)
        asked_values_.insert({attribute.name, query::WordOf(attribute.value)});
    }
    if (!query::IsGenericType(description.type)) {
      SHERLOCK_RETURN_IF_ERROR(ExpandClass(description.type, "the object type", context));
    }
    for (const query::Attribute& attribute : description.attributes) {
      SHERLOCK_RETURN_IF_ERROR(Attribute(attribute, context));
    }
    return Status::Ok();
  }

  Status Keyword(const std::string& keyword) {
    if (auto refused = OutOfScopeFor(p_.kb_, keyword, "")) return Refuse(":" + keyword, *refused);
    const AttributeBinding* binding = FindAttributeBinding(keyword);
    if (binding == nullptr || binding->annotation_type.empty()) {
      if (auto refused = OutOfScopeFor(p_.kb_, "", keyword)) {
        return Refuse(":" + keyword, *refused);
      }
      return FailedPrecondition("no annotator can perceive :" + keyword);
    }
    return WithOutOfScope(keyword, Serve({binding->annotation_type, false, keyword, "",
                                          "asked for: :" + keyword, true}));
  }

  // Inspect: from the class (and shape) of the believed object and the keyword asked, the expert
  // the knowledge base names for it (expert_knowledge.ttl); the keyword's general producer when
  // no rule applies.
  Status InspectKeyword(const std::string& keyword, const std::string& id,
                        const InspectedObject& object) {
    std::vector<std::string> serving;
    for (const ExpertRule& rule : rules_) {
      if (std::find(rule.serves.begin(), rule.serves.end(), keyword) == rule.serves.end()) continue;
      std::string why;
      if (!RuleApplies(p_.kb_, rule, object, &why)) {
        serving.push_back(rule.annotator);
        continue;
      }
      const AnnotatorDescriptor* d = p_.registry_.Find(rule.annotator);
      if (d == nullptr) continue;
      return Add(*d, "inspect :" + keyword + " of #" + id + (why.empty() ? "" : " (" + why + ")"));
    }
    if (!serving.empty()) {
      plan_.notes.push_back(":" + keyword + " of #" + id + ": " + Join(serving) +
                            " not planned (the knowledge base does not apply " +
                            (serving.size() == 1 ? "it" : "them") + " to " +
                            (object.cls ? p_.kb_.ontology().Class(*object.cls).local_name
                                        : std::string("an object of unknown class")) +
                            ")");
    }
    return Keyword(keyword);
  }

  // A count by volume (the paper's "count product AN... in a facing"): the expert the knowledge
  // base names for counting objects of the class (sk:servesAttribute "count"), told the facing
  // and the product's size, after only the continuous steps that make what it reads. Nothing
  // else of the continuous pipeline runs: a count needs no object hypotheses, colours or shapes.
  Status CountByVolume(const PipelineSpec& continuous, ClassId cls,
                       const std::array<double, 3>& size_m, const CountRegion& region) {
    const std::string name = p_.kb_.ontology().Class(cls).local_name;
    const InspectedObject object{cls, {}};
    const AnnotatorDescriptor* expert = nullptr;
    std::string why;
    for (const ExpertRule& rule : rules_) {
      if (std::find(rule.serves.begin(), rule.serves.end(), "count") == rule.serves.end()) continue;
      why.clear();
      if (!RuleApplies(p_.kb_, rule, object, &why)) continue;
      expert = p_.registry_.Find(rule.annotator);
      if (expert != nullptr) break;
    }
    if (expert == nullptr) {
      return FailedPrecondition("count: the knowledge base names no expert that counts " + name +
                                " by volume");
    }
    const std::map<std::string, ParameterValue> params = {
        {"facing_x", region.x},          {"facing_y", region.y},
        {"facing_z", region.z},          {"width_m", region.width_m},
        {"product_width_m", size_m[0]},  {"product_depth_m", size_m[1]},
        {"product_height_m", size_m[2]}, {"product_class", name}};
    for (const auto& [parameter, value] : params) {
      const bool known = std::any_of(expert->parameters.begin(), expert->parameters.end(),
                                     [&](const ParameterSpec& p) { return p.name == parameter; });
      if (!known) {
        return FailedPrecondition("count: " + expert->name + " takes no parameter '" + parameter +
                                  "' for the facing");
      }
    }
    SHERLOCK_RETURN_IF_ERROR(StartWithProducersOf(continuous, *expert));
    char reason[240];
    std::snprintf(reason, sizeof reason,
                  "count of %s in the facing at (%.3f %.3f %.3f), %.1f cm wide: by volume, one %s "
                  "is %.3f m deep",
                  name.c_str(), region.x, region.y, region.z, 100 * region.width_m, name.c_str(),
                  size_m[1]);
    SHERLOCK_RETURN_IF_ERROR(
        Add(*expert, std::string(reason) + (why.empty() ? "" : " (" + why + ")")));
    order_.back().params = params;  // Add put it last: its inputs were all planned already
    plan_.counting_expert = expert->name;
    char note[200];
    std::snprintf(note, sizeof note,
                  "one %s is %g x %g x %g m (sk:productWidth, productDepth, productHeight); "
                  "products hidden behind the first are counted",
                  name.c_str(), size_m[0], size_m[1], size_m[2]);
    plan_.notes.push_back(note);
    return Status::Ok();
  }

  Status Refuse(const std::string& asked, const OutOfScopeExpert& expert) const {
    return FailedPrecondition(asked + " asks for " + expert.name +
                              ", which Sherlock refuses: " + expert.refusal);
  }

  // A failed attribute that only an out-of-scope expert would perceive says so.
  Status WithOutOfScope(const std::string& attribute, Status status) const {
    if (status.ok() || status.code() != StatusCode::kFailedPrecondition) return status;
    if (auto refused = OutOfScopeFor(p_.kb_, "", attribute)) {
      return FailedPrecondition(status.message() + "; only " + refused->name +
                                " would perceive it: " + refused->refusal);
    }
    return status;
  }

  Status Finish() {
    SHERLOCK_RETURN_IF_ERROR(AddSpecialisedGenerators());
    SHERLOCK_RETURN_IF_ERROR(EnsureHypotheses());
    SHERLOCK_RETURN_IF_ERROR(Sort());
    AddContext();
    return Status::Ok();
  }

  Plan TakePlan() { return std::move(plan_); }

 private:
  struct Entry {
    const AnnotatorDescriptor* descriptor;
    std::string reason;
    bool from_continuous = false;
    std::map<std::string, ParameterValue> params;  // set by the query
  };

  // Only the continuous steps that make what `d` reads (and what those read), in their order.
  Status StartWithProducersOf(const PipelineSpec& continuous, const AnnotatorDescriptor& d) {
    std::vector<const AnnotatorDescriptor*> steps;
    for (const StepSpec& step : continuous.steps) {
      const AnnotatorDescriptor* s = p_.registry_.Find(step.annotator);
      if (s == nullptr) {
        return NotFound("continuous pipeline '" + continuous.name + "': no annotator '" +
                        step.annotator + "'");
      }
      steps.push_back(s);
    }
    std::set<std::pair<std::string, bool>> needed;  // (type, is_view)
    const auto need_inputs_of = [&](const AnnotatorDescriptor& a) {
      for (const auto& v : a.input_views) {
        if (!IsSensorView(v)) needed.insert({v, true});
      }
      for (const auto& t : a.input_annotations) needed.insert({t, false});
    };
    need_inputs_of(d);
    std::vector<char> keep(steps.size(), 0);
    for (size_t i = steps.size(); i-- > 0;) {
      for (const auto& [type, is_view] : needed) {
        const OutputSpec* out = steps[i]->Output(type);
        if (out != nullptr && out->is_view == is_view) keep[i] = 1;
      }
      if (keep[i]) need_inputs_of(*steps[i]);
    }
    for (size_t i = 0; i < steps.size(); ++i) {
      if (!keep[i] || Planned(steps[i]->name)) continue;
      SHERLOCK_RETURN_IF_ERROR(CheckCapabilities(*steps[i], "in the continuous pipeline"));
      order_.push_back(
          {steps[i], "continuous pipeline step, makes what " + d.name + " reads", true});
      plan_.continuous_steps.push_back(continuous.steps[i]);
    }
    return Status::Ok();
  }

  bool Planned(const std::string& name) const {
    return std::any_of(order_.begin(), order_.end(),
                       [&](const Entry& e) { return e.descriptor->name == name; });
  }

  Status CheckCapabilities(const AnnotatorDescriptor& d, const std::string& why) const {
    for (const std::string& capability : d.capabilities) {
      if (!p_.robot_.Has(capability)) {
        return FailedPrecondition(d.name + " needs the robot capability '" + capability +
                                  "', which robot '" + p_.robot_.name + "' lacks (" + why + ")");
      }
    }
    return Status::Ok();
  }

  Status Attribute(const query::Attribute& attribute, const std::string& context) {
    const std::string printed = query::Print(attribute);
    const std::string reason = "asked for: " + printed + context;
    if (auto refused = OutOfScopeFor(p_.kb_, query::WordOf(attribute.value), "")) {
      return Refuse(printed, *refused);
    }
    if (auto refused = OutOfScopeFor(p_.kb_, attribute.name, "")) return Refuse(printed, *refused);
    const AttributeBinding* binding = FindAttributeBinding(attribute.name);
    if (binding == nullptr) {
      return FailedPrecondition("no annotator can perceive the attribute '" + attribute.name +
                                "' of " + printed);
    }
    switch (binding->kind) {
      case AttributeBinding::Kind::kClass: {
        const std::string word = query::WordOf(attribute.value);
        if (word.empty()) {
          return InvalidArgument(printed + ": " + attribute.name + " takes a class name");
        }
        return ExpandClass(word, printed, context);
      }
      case AttributeBinding::Kind::kRelation:
        return Relation(attribute, *binding, reason);
      case AttributeBinding::Kind::kPerceived:
        return WithOutOfScope(attribute.name,
                              Serve({binding->annotation_type, false, attribute.name,
                                     query::WordOf(attribute.value), reason, true}));
    }
    return Status::Ok();
  }

  // Spatial and part relations need the objects' geometry, and whatever describes the
  // reference object; a named region or category needs the Location annotation.
  Status Relation(const query::Attribute& attribute, const AttributeBinding& binding,
                  const std::string& reason) {
    const query::Value* target = &attribute.value;
    if (attribute.value.Is<query::Relation>()) {
      target = &*attribute.value.As<query::Relation>().target;
      SHERLOCK_RETURN_IF_ERROR(Serve({"Geometry", false, "", "", reason, true}));
    } else {
      SHERLOCK_RETURN_IF_ERROR(Serve({binding.annotation_type, false, "", "", reason, true}));
    }
    if (const query::Description* d = target->description()) {
      return Description(*d, " (the reference of " + attribute.name + ")");
    }
    if (target->Is<query::List>()) {
      for (const query::Value& item : target->As<query::List>().items) {
        if (const query::Description* d = item.description()) {
          SHERLOCK_RETURN_IF_ERROR(Description(*d, " (the reference of " + attribute.name + ")"));
        }
      }
    }
    return Status::Ok();
  }

  // (class X) / (type X) / a description of type X: perceive the visual properties of X and of
  // every class below it.
  Status ExpandClass(const std::string& name, const std::string& asked,
                     const std::string& context) {
    auto cls = p_.kb_.FindClass(name);
    if (!cls.ok()) {
      return FailedPrecondition(asked + context + ": " + cls.status().message() +
                                " in the knowledge base");
    }
    asked_classes_.push_back(*cls);
    const Ontology& o = p_.kb_.ontology();
    std::map<std::pair<std::string, std::string>, std::vector<std::string>> facts;
    for (ClassId c : p_.kb_.SelfAndSubClasses(*cls)) {
      for (const VisualFact& f : p_.kb_.VisualProperties(c)) {
        facts[{f.attribute, f.value}].push_back(o.Class(c).local_name);
      }
    }
    for (const auto& [fact, classes] : facts) asked_values_.insert(fact);
    // Experts that recognise objects of the class (or of a class below it) by themselves: a
    // Classification domain naming it (HandleDetector: Handle).
    for (const AnnotatorDescriptor* d : p_.registry_.Descriptors()) {
      const OutputSpec* out = d->Output("Classification");
      if (out == nullptr) continue;
      for (const std::string& value : out->domain) {
        auto recognised = p_.kb_.FindClass(value);
        if (!recognised.ok() || !p_.kb_.IsSubClassOf(*recognised, *cls)) continue;
        SHERLOCK_RETURN_IF_ERROR(
            Add(*d, d->name + " recognises " + value + ", from " + asked + context));
        break;
      }
    }
    for (const auto& [fact, classes] : facts) {
      const std::string reason = "visual property (" + fact.first + " " + fact.second + ") of " +
                                 Join(classes) + ", from " + asked + context;
      const AttributeBinding* binding = FindAttributeBinding(fact.first);
      if (binding == nullptr || binding->annotation_type.empty()) continue;
      SHERLOCK_RETURN_IF_ERROR(
          Serve({binding->annotation_type, false, fact.first, fact.second, reason, false}));
    }
    return Status::Ok();
  }

  // Whether `d`'s output `type` can tell `value`: exactly, approximately (the domain has a more
  // general word: asked cylinder, told round), or not at all.
  enum class Fit { kNo, kApproximate, kExact };
  Fit DomainFit(const AnnotatorDescriptor& d, const Need& need, std::string* general) const {
    const OutputSpec* out = d.Output(need.type);
    if (out == nullptr || out->is_view != need.is_view) return Fit::kNo;
    if (need.value.empty() || out->domain.empty()) return Fit::kExact;
    for (const auto& v : out->domain) {
      if (p_.kb_.ValueSatisfies(need.attribute, need.value, v)) return Fit::kExact;
    }
    for (const auto& v : out->domain) {
      if (p_.kb_.ValueSatisfies(need.attribute, v, need.value)) {
        *general = v;
        return Fit::kApproximate;
      }
    }
    return Fit::kNo;
  }

  // 0: general, or specialised for something the query asks; 1: specialised for something
  // else (FlatObjects when nobody asks for flat things).
  int Specialisation(const AnnotatorDescriptor& d) const {
    const auto specialities = p_.kb_.SpecialisedFor(d.name);
    if (specialities.empty()) return 0;
    for (const VisualFact& f : specialities) {
      for (const auto& [attribute, value] : asked_values_) {
        if (attribute == f.attribute && p_.kb_.ValueSatisfies(attribute, f.value, value)) return 0;
      }
    }
    return 1;
  }

  // Soft needs that cannot be met become notes.
  Status Soft(const Need& need, Status status) {
    if (status.ok() || need.hard) return status;
    plan_.notes.push_back("not perceived: " + need.reason + ": " + status.message());
    return Status::Ok();
  }

  Status Serve(const Need& need) { return Soft(need, ServeOrFail(need)); }

  Status ServeOrFail(const Need& need) {
    const std::string asked = need.value.empty() ? need.type : need.attribute + " " + need.value;
    std::vector<const AnnotatorDescriptor*> producers;
    std::vector<const AnnotatorDescriptor*> approximate;
    std::vector<std::string> domains;
    std::string general;
    for (const AnnotatorDescriptor* d : p_.registry_.Descriptors()) {
      const OutputSpec* out = d->Output(need.type);
      if (out == nullptr || out->is_view != need.is_view) continue;
      domains.push_back(d->name + " gives " + (out->domain.empty() ? "any" : Join(out->domain)));
      switch (DomainFit(*d, need, &general)) {
        case Fit::kExact:
          producers.push_back(d);
          break;
        case Fit::kApproximate:
          approximate.push_back(d);
          break;
        case Fit::kNo:
          break;
      }
    }
    if (domains.empty()) {
      return FailedPrecondition("no annotator produces " + need.type + ", so " +
                                (need.value.empty() ? need.type : "(" + asked + ")") +
                                " cannot be perceived (" + need.reason + ")");
    }
    if (producers.empty() && !approximate.empty()) {
      plan_.notes.push_back("(" + asked + ") is perceived as " + general + " (" + need.value +
                            " is a kind of " + general + ")");
      producers = approximate;
    }
    if (producers.empty()) {
      return FailedPrecondition("no annotator can tell (" + asked + "): " + Join(domains, "; ") +
                                " (" + need.reason + ")");
    }
    for (const AnnotatorDescriptor* d : producers) {
      if (Planned(d->name)) return Status::Ok();
    }
    const auto runnable = [&](const AnnotatorDescriptor* d) {
      return std::all_of(d->capabilities.begin(), d->capabilities.end(),
                         [&](const std::string& c) { return p_.robot_.Has(c); });
    };
    std::stable_sort(producers.begin(), producers.end(),
                     [&](const AnnotatorDescriptor* a, const AnnotatorDescriptor* b) {
                       if (runnable(a) != runnable(b)) return runnable(a);
                       if (Specialisation(*a) != Specialisation(*b)) {
                         return Specialisation(*a) < Specialisation(*b);
                       }
                       if (a->cost_ms != b->cost_ms) return a->cost_ms < b->cost_ms;
                       return a->name < b->name;
                     });
    return Add(*producers.front(), need.reason);
  }

  // Adds `d` after its missing prerequisites (depth first, so the order is already one that
  // respects every dependency on the annotators added here).
  Status Add(const AnnotatorDescriptor& d, const std::string& reason) {
    if (Planned(d.name)) return Status::Ok();
    if (std::find(chain_.begin(), chain_.end(), d.name) != chain_.end()) {
      std::vector<std::string> cycle(std::find(chain_.begin(), chain_.end(), d.name), chain_.end());
      cycle.push_back(d.name);
      return FailedPrecondition("the prerequisites form a cycle: " + Join(cycle, " -> "));
    }
    SHERLOCK_RETURN_IF_ERROR(CheckCapabilities(d, reason));
    chain_.push_back(d.name);
    std::vector<Need> inputs;
    for (const auto& v : d.input_views) {
      if (!IsSensorView(v)) inputs.push_back({v, true, "", "", "prerequisite of " + d.name, true});
    }
    for (const auto& a : d.input_annotations) {
      inputs.push_back({a, false, "", "", "prerequisite of " + d.name, true});
    }
    for (Need& input : inputs) {
      if (Produced(input)) continue;
      input.reason += ": " + input.type;
      const Status status = ServeOrFail(input);
      if (!status.ok()) {
        chain_.pop_back();
        return status;
      }
    }
    chain_.pop_back();
    order_.push_back({&d, reason, false});
    return Status::Ok();
  }

  bool Produced(const Need& need) const {
    return std::any_of(order_.begin(), order_.end(), [&](const Entry& e) {
      const OutputSpec* out = e.descriptor->Output(need.type);
      return out != nullptr && out->is_view == need.is_view;
    });
  }

  // The general generators miss what a specialised one is made for (3D clusters do not see a
  // knife lying flat, nor a glass without depth), even where a continuous annotator would
  // describe it: a query that asks for a generator's speciality, itself or through a class's
  // visual properties, plans that generator (annotator_knowledge.ttl).
  Status AddSpecialisedGenerators() {
    for (const AnnotatorDescriptor* d : p_.registry_.Descriptors()) {
      if (!MakesHypotheses(*d) || Planned(d->name) || !CheckCapabilities(*d, "").ok()) continue;
      for (const VisualFact& f : p_.kb_.SpecialisedFor(d->name)) {
        const auto asked = std::find_if(asked_values_.begin(), asked_values_.end(), [&](auto& v) {
          return v.first == f.attribute && p_.kb_.ValueSatisfies(v.first, f.value, v.second);
        });
        if (asked == asked_values_.end()) continue;
        SHERLOCK_RETURN_IF_ERROR(Add(*d, d->name + " is made for (" + f.attribute + " " + f.value +
                                             "), asked: (" + asked->first + " " + asked->second +
                                             ")"));
        break;
      }
    }
    return Status::Ok();
  }

  // Per-hypothesis annotators need a hypothesis generator before them.
  Status EnsureHypotheses() {
    bool needed = false;
    for (const Entry& e : order_) {
      if (MakesHypotheses(*e.descriptor)) return Status::Ok();
      needed = needed || e.descriptor->per_hypothesis;
    }
    if (!needed) return Status::Ok();
    std::vector<const AnnotatorDescriptor*> generators;
    for (const AnnotatorDescriptor* d : p_.registry_.Descriptors()) {
      if (MakesHypotheses(*d)) generators.push_back(d);
    }
    if (generators.empty()) return FailedPrecondition("no annotator generates object hypotheses");
    std::stable_sort(generators.begin(), generators.end(), [&](auto* a, auto* b) {
      const bool ra = CheckCapabilities(*a, "").ok(), rb = CheckCapabilities(*b, "").ok();
      if (ra != rb) return ra;
      if (Specialisation(*a) != Specialisation(*b)) return Specialisation(*a) < Specialisation(*b);
      return a->cost_ms < b->cost_ms;
    });
    return Add(*generators.front(), "object hypotheses for the annotators that describe them");
  }

  // Kahn's algorithm over the dependencies between planned steps; ties keep the order in which
  // steps were planned, so the continuous pipeline keeps its own order.
  Status Sort() {
    std::vector<const AnnotatorDescriptor*> descriptors;
    for (const Entry& e : order_) descriptors.push_back(e.descriptor);
    const size_t n = order_.size();
    std::vector<std::set<size_t>> before(n);  // before[i]: steps that must run before i
    for (size_t i = 0; i < n; ++i) {
      std::vector<std::pair<std::string, bool>> inputs;
      for (const auto& v : descriptors[i]->input_views) inputs.push_back({v, true});
      for (const auto& a : descriptors[i]->input_annotations) inputs.push_back({a, false});
      for (size_t j = 0; j < n; ++j) {
        if (i == j) continue;
        for (const auto& [type, is_view] : inputs) {
          const OutputSpec* out = descriptors[j]->Output(type);
          if (out != nullptr && out->is_view == is_view) before[i].insert(j);
        }
        // Hypothesis generators come before the per-hypothesis annotators.
        if (MakesHypotheses(*descriptors[j]) && !MakesHypotheses(*descriptors[i]) &&
            descriptors[i]->per_hypothesis) {
          before[i].insert(j);
        }
      }
    }
    std::vector<char> done(n, 0);
    for (size_t placed = 0; placed < n; ++placed) {
      size_t next = n;
      for (size_t i = 0; i < n && next == n; ++i) {
        if (done[i]) continue;
        if (std::all_of(before[i].begin(), before[i].end(), [&](size_t j) { return done[j]; })) {
          next = i;
        }
      }
      if (next == n) {
        std::vector<std::string> stuck;
        for (size_t i = 0; i < n; ++i) {
          if (!done[i]) stuck.push_back(descriptors[i]->name);
        }
        return FailedPrecondition("the prerequisites form a cycle among: " + Join(stuck));
      }
      done[next] = 1;
      plan_.steps.push_back({order_[next].descriptor->name,
                             order_[next].reason,
                             order_[next].from_continuous,
                             {},
                             order_[next].params});
    }
    return Status::Ok();
  }

  // Context through knowledge: restrict the hypothesis generators to the regions of believed
  // objects in or on which the asked-for objects are usually found. What this reads of the
  // beliefs has to be in Planner::BeliefKey, or cached plans go stale.
  void AddContext() {
    if (beliefs_ == nullptr || asked_classes_.empty()) return;
    const Ontology& o = p_.kb_.ontology();
    std::vector<RegionRestriction> regions;
    const std::vector<CandidateObject> objects = beliefs_->Objects();
    for (ClassId asked : asked_classes_) {
      for (const UsualPlace& place : p_.kb_.UsualPlaces(asked)) {
        for (const CandidateObject& object : objects) {
          auto cls = p_.kb_.FindClass(object.class_name);
          if (object.class_name.empty() || !cls.ok() || !p_.kb_.IsSubClassOf(*cls, place.place)) {
            continue;
          }
          const std::string because = o.Class(place.declared_on).local_name + " isFound" +
                                      (place.relation == "in" ? "In " : "On ") +
                                      o.Class(place.place).local_name;
          regions.push_back({object.id, place.relation, because, object.X_WO, object.extent_m});
        }
      }
    }
    if (regions.empty()) return;
    for (PlannedStep& step : plan_.steps) {
      if (MakesHypotheses(*p_.registry_.Find(step.annotator))) step.regions = regions;
    }
  }

  const Planner& p_;
  const BelievedObjects* beliefs_;
  std::vector<ExpertRule> rules_;
  std::vector<Entry> order_;
  std::vector<std::string> chain_;  // annotators being added, for cycle detection
  std::vector<ClassId> asked_classes_;
  std::set<std::pair<std::string, std::string>> asked_values_;  // (attribute, value) wanted
  Plan plan_;
};

Planner::Planner(const Registry& registry, const KnowledgeBase& kb, RobotDescription robot)
    : registry_(registry), kb_(kb), robot_(std::move(robot)) {}

Result<Plan> Planner::PlanDescription(const query::Description& description,
                                      const PipelineSpec& continuous,
                                      const BelievedObjects* beliefs) const {
  PlanBuilder builder(*this, beliefs);
  SHERLOCK_RETURN_IF_ERROR(builder.Start(continuous));
  SHERLOCK_RETURN_IF_ERROR(builder.Description(description, ""));
  SHERLOCK_RETURN_IF_ERROR(builder.Finish());
  return builder.TakePlan();
}

std::string Planner::BeliefKey(const query::Query& query,
                               const std::vector<CandidateObject>& believed) {
  // Separators no id, class name or shape word holds.
  constexpr char kField = '\x1f';
  constexpr char kRecord = '\x1e';
  std::string key;
  if (const auto* inspect = std::get_if<query::InspectQuery>(&query.body)) {
    for (const CandidateObject& o : believed) {  // the first one PlanQuery takes
      if (o.id != inspect->object_id && o.id != "#" + inspect->object_id) continue;
      key += o.id + kField + o.class_name;
      if (const auto it = o.symbols.find("shape"); it != o.symbols.end()) {
        for (const ScoredValue& v : it->second) key += kField + v.value;
      }
      break;
    }
    return key;
  }
  for (const CandidateObject& o : believed) {
    if (o.class_name.empty()) continue;
    key += o.id + kField + o.class_name;
    // The box a region searches, to the centimetre: a cached plan searches where the object is
    // now, and the jitter of a standing object's belief keeps the key.
    if (o.X_WO) {
      const Eigen::Vector3d& p = o.X_WO->translation();
      for (double v : {p.x(), p.y(), p.z(), o.extent_m.x(), o.extent_m.y(), o.extent_m.z()}) {
        key += kField + std::to_string(std::lround(v * 100));
      }
    }
    key += kRecord;
  }
  return key;
}

Result<Plan> Planner::PlanQuery(const query::Query& query, const PipelineSpec& continuous,
                                const BelievedObjects* beliefs) const {
  if (const auto* detect = std::get_if<query::DetectQuery>(&query.body)) {
    return PlanDescription(detect->description, continuous, beliefs);
  }
  if (const auto* task = std::get_if<query::TaskQuery>(&query.body)) {
    if (!task->target) return InvalidArgument("a task without a target needs no pipeline");
    if (task->verb != query::Verb::kCount)
      return PlanDescription(*task->target, continuous, beliefs);
    // A count: of a product of known size in a facing, by volume; else of the believed objects
    // that match its target (in its region), which a detect of the target finds.
    SHERLOCK_ASSIGN_OR_RETURN(std::optional<CountRegion> region, CountRegionOf(*task->target));
    const query::Description target = WithoutTaskAttributes(*task->target);
    if (region) {
      auto cls = kb_.FindClass(ClassNamed(target));
      const auto size = cls.ok() ? ProductSize(kb_, *cls) : std::nullopt;
      if (size) {
        PlanBuilder builder(*this, beliefs);
        SHERLOCK_RETURN_IF_ERROR(builder.CountByVolume(continuous, *cls, *size, *region));
        SHERLOCK_RETURN_IF_ERROR(builder.Finish());
        return builder.TakePlan();
      }
    }
    return PlanDescription(target, continuous, beliefs);
  }
  const auto& inspect = std::get<query::InspectQuery>(query.body);
  PlanBuilder builder(*this, beliefs);
  SHERLOCK_RETURN_IF_ERROR(builder.Start(continuous));
  // The inspected object as the belief state knows it: its class and perceived shape.
  InspectedObject object;
  if (beliefs != nullptr) {
    for (const CandidateObject& o : beliefs->Objects()) {
      if (o.id != inspect.object_id && o.id != "#" + inspect.object_id) continue;
      if (!o.class_name.empty()) {
        auto cls = kb_.FindClass(o.class_name);
        if (cls.ok()) object.cls = *cls;
      }
      if (const auto it = o.symbols.find("shape"); it != o.symbols.end()) {
        for (const ScoredValue& v : it->second) object.shapes.push_back(v.value);
      }
      break;
    }
  }
  for (const query::Keyword& k : inspect.keywords) {
    SHERLOCK_RETURN_IF_ERROR(builder.InspectKeyword(k.name, inspect.object_id, object));
  }
  SHERLOCK_RETURN_IF_ERROR(builder.Finish());
  return builder.TakePlan();
}

}  // namespace sherlock::kb
