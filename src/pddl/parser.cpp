#include "pddl/parser.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "io/file_error.hpp"
#include "io/text_file.hpp"
#include "pddl/number.hpp"
#include "pddl/sexpr.hpp"
#include "pddl/syntax_error.hpp"

namespace mba::pddl {
namespace {

// Requirements PDDL defines that MBA does not implement, so that a domain
// using them is refused by name rather than misread.
const std::set<std::string, std::less<>> kKnownUnsupported = {":continuous-effects",
                                                              ":preferences",
                                                              ":constraints",
                                                              ":action-costs",
                                                              ":object-fluents",
                                                              ":timed-initial-fluents",
                                                              ":numeric-fluents-with-objects"};

// What surrounds an effect while it is read: the (forall ...) variables and
// the (when ...) conditions it is under.
struct EffectContext {
  std::vector<TypedName> variables;
  std::vector<Condition> conditions;
};

struct Signature {
  std::vector<TypedName> parameters;
};

// What names an expression may use where it is parsed.
struct Scope {
  const std::vector<TypedName>* variables = nullptr;
  bool ground = false;              // a problem's goal or init: no variables
  bool duration_allowed = false;    // ?duration, inside a durative action
  bool total_time_allowed = false;  // total-time, inside a metric
};

class Parser {
 public:
  explicit Parser(const std::string& file) : file_(file) {}

  Domain domain(std::string_view text) {
    const SExpr& root = single_define(text);
    Domain d;
    d.name = header_name(root, "domain");
    // What is derived is known before any action is read: no effect may set it.
    for (std::size_t i = 2; i < root.items.size(); ++i) {
      const SExpr& s = root.items[i];
      if (s.head() == ":derived" && s.items.size() > 1 && s.items[1].is_list && !s.items[1].items.empty() &&
          s.items[1].items[0].is_atom())
        derived_names_.insert(s.items[1].items[0].atom);
    }
    for (std::size_t i = 2; i < root.items.size(); ++i) domain_section(root.items[i], d);
    check_stratified(d);
    return d;
  }

  Problem problem(std::string_view text, const Domain& domain) {
    domain_ = &domain;
    for (const auto& p : domain.predicates) predicates_[p.name] = p;
    for (const auto& f : domain.functions) functions_[f.name] = f;
    for (const auto& c : domain.constants) objects_[c.name] = c.type;
    const SExpr& root = single_define(text);
    Problem p;
    p.name = header_name(root, "problem");
    bool has_goal = false;
    for (std::size_t i = 2; i < root.items.size(); ++i) {
      const SExpr& section = root.items[i];
      const std::string& key = section.head();
      if (key == ":domain") {
        expect_size(section, 2, "(:domain NAME)");
        p.domain_name = symbol(section.items[1], "a domain name");
        if (p.domain_name != domain.name)
          fail(section.items[1],
               fmt::format("problem is for domain '{}', but the domain is '{}'", p.domain_name, domain.name));
      } else if (key == ":requirements") {
        p.requirements = requirements(section);
      } else if (key == ":objects") {
        p.objects = typed_list(section, 1, true);
        for (const auto& o : p.objects) {
          if (objects_.contains(o.name)) fail(section, fmt::format("object '{}' is declared twice", o.name));
          objects_[o.name] = o.type;
        }
      } else if (key == ":init") {
        for (std::size_t j = 1; j < section.items.size(); ++j) init_item(section.items[j], p);
      } else if (key == ":goal") {
        expect_size(section, 2, "(:goal CONDITION)");
        p.goal = condition(section.items[1], Scope{.ground = true});
        has_goal = true;
      } else if (key == ":metric") {
        expect_size(section, 3, "(:metric minimize|maximize EXPRESSION)");
        Metric m;
        const std::string direction = symbol(section.items[1], "minimize or maximize");
        if (direction != "minimize" && direction != "maximize")
          fail(section.items[1], fmt::format("expected minimize or maximize, found '{}'", direction));
        m.minimize = direction == "minimize";
        m.expression = expression(section.items[2], Scope{.ground = true, .total_time_allowed = true});
        p.metric = m;
      } else {
        fail(section, fmt::format("unknown problem section '{}' (expected :domain, :requirements, :objects, :init, "
                                  ":goal or :metric)",
                                  describe(section)));
      }
    }
    if (p.domain_name.empty()) fail(root, "the problem names no (:domain ...)");
    if (!has_goal) fail(root, "the problem has no (:goal ...)");
    return p;
  }

 private:
  [[noreturn]] void fail(const SExpr& at, const std::string& message) const {
    throw SyntaxError(file_, at.line, at.column, message);
  }

  static std::string describe(const SExpr& e) {
    if (e.is_atom()) return e.atom;
    if (!e.head().empty()) return e.head();
    return "(...)";
  }

  const SExpr& single_define(std::string_view text) {
    top_ = read_sexprs(text, file_);
    if (top_.empty()) throw SyntaxError(file_, 1, 1, "expected (define ...), found an empty text");
    if (top_.size() > 1) fail(top_[1], "expected one (define ...) only; this text goes on after it");
    const SExpr& root = top_.front();
    if (root.head() != "define") fail(root, "expected (define ...)");
    if (root.items.size() < 2) fail(root, "expected (define (domain NAME) ...) or (define (problem NAME) ...)");
    return root;
  }

  std::string header_name(const SExpr& root, const char* what) {
    const SExpr& header = root.items[1];
    if (header.head() != what || header.items.size() != 2) fail(header, fmt::format("expected ({} NAME)", what));
    return symbol(header.items[1], fmt::format("a {} name", what));
  }

  std::string symbol(const SExpr& e, const std::string& expected) const {
    if (e.is_list || e.atom.empty())
      fail(e, fmt::format("expected {}, found {}", expected, e.is_list ? "a list" : "nothing"));
    return e.atom;
  }

  void expect_size(const SExpr& e, std::size_t n, const char* form) const {
    if (!e.is_list || e.items.size() != n) fail(e, fmt::format("expected {}", form));
  }

  std::vector<std::string> requirements(const SExpr& section) const {
    std::vector<std::string> out;
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const std::string flag = symbol(section.items[i], "a requirement such as :strips");
      if (std::ranges::find(kSupportedRequirements, flag) == std::end(kSupportedRequirements)) {
        if (kKnownUnsupported.contains(flag))
          fail(section.items[i], fmt::format("requirement {} is not supported by MBA's PDDL reader", flag));
        fail(section.items[i], fmt::format("unknown requirement '{}'", flag));
      }
      out.push_back(flag);
    }
    return out;
  }

  // name* [- type] ... ; a type may be (either t1 t2 ...), kept as that
  // text (see either_members).
  std::vector<TypedName> typed_list(const SExpr& list, std::size_t from, bool check_types,
                                    const char* default_type = "object") {
    std::vector<TypedName> out;
    std::size_t untyped_from = 0;
    for (std::size_t i = from; i < list.items.size(); ++i) {
      const SExpr& item = list.items[i];
      if (item.is_symbol("-")) {
        if (i + 1 >= list.items.size()) fail(item, "expected a type after '-'");
        const SExpr& type = list.items[i + 1];
        const std::string name = type_name(type, check_types);
        for (std::size_t k = untyped_from; k < out.size(); ++k) out[k].type = name;
        untyped_from = out.size();
        ++i;
        continue;
      }
      out.push_back(TypedName{symbol(item, "a name"), default_type});
    }
    return out;
  }

  // A type name, or (either t1 t2 ...) as the text "(either t1 t2)".
  std::string type_name(const SExpr& type, bool check_types) const {
    if (!type.is_list) {
      const std::string name = symbol(type, "a type name");
      if (check_types) check_type(type, name);
      return name;
    }
    if (type.head() != "either" || type.items.size() < 2) fail(type, "expected a type name or (either TYPE ...)");
    std::string text = "(either";
    for (std::size_t k = 1; k < type.items.size(); ++k) {
      const std::string member = symbol(type.items[k], "a type name in (either ...)");
      if (check_types) check_type(type.items[k], member);
      text += ' ' + member;
    }
    return text + ')';
  }

  void check_type(const SExpr& at, const std::string& name) const {
    if (name == "object" || name == "number") return;
    if (std::ranges::find(types_, name, &TypedName::name) == types_.end() &&
        (domain_ == nullptr || std::ranges::find(domain_->types, name, &TypedName::name) == domain_->types.end()))
      fail(at, fmt::format("type '{}' is not declared in (:types ...)", name));
  }

  void domain_section(const SExpr& section, Domain& d) {
    const std::string& key = section.head();
    if (key == ":requirements") {
      d.requirements = requirements(section);
    } else if (key == ":types") {
      for (auto& t : typed_list(section, 1, false)) {
        if (t.type.starts_with("(either"))
          fail(section, fmt::format("type '{}': a type's parent must be one type, not {}", t.name, t.type));
        // Declared again (IPC 2006 storage: "area - object" then "area crate
        // - surface"): a parent more specific than object replaces object.
        const auto earlier = std::ranges::find(d.types, t.name, &TypedName::name);
        if (earlier == d.types.end()) {
          d.types.push_back(t);
        } else if (earlier->type == "object") {
          earlier->type = t.type;
        } else if (t.type != "object" && t.type != earlier->type) {
          fail(section,
               fmt::format("type '{}' is declared twice, with parents '{}' and '{}'", t.name, earlier->type, t.type));
        }
      }
      // A parent named only after '-' is a type too, a child of object.
      for (std::size_t i = 0; i < d.types.size(); ++i) {
        const std::string parent = d.types[i].type;
        if (parent != "object" && std::ranges::find(d.types, parent, &TypedName::name) == d.types.end())
          d.types.push_back(TypedName{parent, "object"});
      }
      // Each type's line of parents must reach object: a cycle (a - b,
      // b - a) would leave every question of subtypes without an end.
      for (const TypedName& t : d.types) {
        std::string at = t.name;
        for (std::size_t steps = 0; at != "object"; ++steps) {
          const auto up = std::ranges::find(d.types, at, &TypedName::name);
          if (up == d.types.end()) break;
          if (steps > d.types.size() || up->type == t.name)
            fail(section, fmt::format("type '{}' is its own ancestor: its parents go round in a circle", t.name));
          at = up->type;
        }
      }
      types_ = d.types;
    } else if (key == ":constants") {
      d.constants = typed_list(section, 1, true);
      for (const auto& c : d.constants) objects_[c.name] = c.type;
    } else if (key == ":predicates") {
      for (std::size_t i = 1; i < section.items.size(); ++i) {
        Skeleton s = skeleton(section.items[i], "a predicate (name ?parameter - type ...)");
        if (predicates_.contains(s.name))
          fail(section.items[i], fmt::format("predicate '{}' is declared twice", s.name));
        predicates_[s.name] = s;
        d.predicates.push_back(std::move(s));
      }
    } else if (key == ":functions") {
      for (std::size_t i = 1; i < section.items.size(); ++i) {
        const SExpr& item = section.items[i];
        if (item.is_symbol("-")) {  // "- number" after a group of functions
          if (i + 1 >= section.items.size() || !section.items[i + 1].is_symbol("number"))
            fail(item, "expected '- number' (only numeric functions are supported)");
          ++i;
          continue;
        }
        Skeleton s = skeleton(item, "a function (name ?parameter - type ...)");
        if (functions_.contains(s.name)) fail(item, fmt::format("function '{}' is declared twice", s.name));
        functions_[s.name] = s;
        d.functions.push_back(std::move(s));
      }
    } else if (key == ":action" || key == ":durative-action") {
      Action a = action(section, key == ":durative-action");
      if (d.find_action(a.name) != nullptr) fail(section, fmt::format("action '{}' is declared twice", a.name));
      d.actions.push_back(std::move(a));
    } else if (key == ":derived") {
      if (section.items.size() != 3) fail(section, "expected (:derived (PREDICATE ?x - type ...) CONDITION)");
      DerivedPredicate r;
      r.head = skeleton(section.items[1], "(PREDICATE ?x - type ...)");
      const auto declared = predicates_.find(r.head.name);
      if (declared == predicates_.end())
        fail(section.items[1], fmt::format("derived predicate '{}' is not declared in :predicates", r.head.name));
      if (declared->second.parameters.size() != r.head.parameters.size())
        fail(section.items[1], fmt::format("'{}' takes {} argument(s), found {}", r.head.name,
                                           declared->second.parameters.size(), r.head.parameters.size()));
      r.body = condition(section.items[2], Scope{.variables = &r.head.parameters});
      derived_sections_.push_back(&section);
      d.derived.push_back(std::move(r));
    } else if (key == ":constraints") {
      fail(section, "(:constraints ...) are not supported");
    } else {
      fail(section, fmt::format("unknown domain section '{}' (expected :requirements, :types, :constants, "
                                ":predicates, :functions, :derived, :action or :durative-action)",
                                describe(section)));
    }
  }

  void check_stratified(const Domain& d) const {
    const Strata strata = stratify(d.derived);
    if (strata.unstratified.empty()) return;
    const auto at =
        std::ranges::find(d.derived, strata.unstratified, [](const DerivedPredicate& r) { return r.head.name; });
    fail(*derived_sections_[static_cast<std::size_t>(at - d.derived.begin())],
         fmt::format("derived predicate '{}' depends on its own negation: the rules are not stratified",
                     strata.unstratified));
  }

  Skeleton skeleton(const SExpr& e, const char* expected) {
    if (!e.is_list || e.items.empty()) fail(e, fmt::format("expected {}", expected));
    Skeleton s;
    s.name = symbol(e.items[0], "a name");
    s.parameters = typed_list(e, 1, true);
    for (const auto& p : s.parameters)
      if (p.name.empty() || p.name[0] != '?') fail(e, fmt::format("parameter '{}' must start with '?'", p.name));
    return s;
  }

  Action action(const SExpr& section, bool durative) {
    if (section.items.size() < 2) fail(section, "expected an action name");
    Action a;
    a.name = symbol(section.items[1], "an action name");
    a.durative = durative;
    bool has_duration = false;
    for (std::size_t i = 2; i < section.items.size(); i += 2) {
      const SExpr& key = section.items[i];
      if (i + 1 >= section.items.size()) fail(key, fmt::format("expected a value after '{}'", describe(key)));
      const SExpr& value = section.items[i + 1];
      const std::string k = symbol(key, "a keyword such as :parameters");
      if (k == ":parameters") {
        if (!value.is_list) fail(value, "expected (?parameter - type ...)");
        a.parameters = typed_list(value, 0, true);
        for (const auto& p : a.parameters)
          if (p.name.empty() || p.name[0] != '?')
            fail(value, fmt::format("parameter '{}' must start with '?'", p.name));
      } else if (k == ":duration" && durative) {
        duration(value, a);
        has_duration = true;
      } else if (k == ":condition" && durative) {
        timed_conditions(value, a);
      } else if (k == ":precondition" && !durative) {
        // A top-level conjunction is kept as its conjuncts, the form the writer prints.
        Condition pre = value.is_list && value.items.empty() ? Condition{} : condition(value, scope_of(a));
        if (pre.kind == ConditionKind::And) {
          for (auto& c : pre.children) a.conditions.push_back(TimedCondition{TimeSpec::AtStart, std::move(c)});
        } else {
          a.conditions.push_back(TimedCondition{TimeSpec::AtStart, std::move(pre)});
        }
      } else if (k == ":effect") {
        if (durative) {
          timed_effects(value, a);
        } else {
          effects(value, TimeSpec::AtStart, scope_of(a), a.effects);
        }
      } else {
        fail(key, fmt::format("unexpected '{}' (expected {})", k,
                              durative ? ":parameters, :duration, :condition or :effect"
                                       : ":parameters, :precondition or :effect"));
      }
    }
    if (durative && !has_duration) fail(section, fmt::format("durative action '{}' has no :duration", a.name));
    return a;
  }

  Scope scope_of(const Action& a) const { return Scope{.variables = &a.parameters, .duration_allowed = a.durative}; }

  // (= ?duration EXPRESSION), or bounds: (>= ?duration MIN), (<= ?duration
  // MAX), or both under (and ...).
  void duration(const SExpr& e, Action& a) {
    static const char* expected = "expected (= ?duration EXPRESSION), or (>= ?duration MIN) and (<= ?duration MAX)";
    Scope scope = scope_of(a);
    scope.duration_allowed = false;  // a duration defined by itself means nothing
    if (e.head() == "at")
      fail(e, "duration constraints at start or at end are not supported; expected them without (at ...)");
    if (e.head() == "=" && e.items.size() == 3 && e.items[1].is_symbol("?duration")) {
      a.duration = expression(e.items[2], scope);
      return;
    }
    std::vector<const SExpr*> bounds;
    if (e.head() == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) bounds.push_back(&e.items[i]);
    } else {
      bounds.push_back(&e);
    }
    if (bounds.empty()) fail(e, expected);
    for (const SExpr* b : bounds) {
      if (b->head() == "at")
        fail(*b, "duration constraints at start or at end are not supported; expected them without (at ...)");
      if ((b->head() != ">=" && b->head() != "<=") || b->items.size() != 3 || !b->items[1].is_symbol("?duration"))
        fail(*b, fmt::format("{}{}", expected, b->head() == "=" ? " (an equality stands alone)" : ""));
      const Comparator c = b->head() == ">=" ? Comparator::GreaterEqual : Comparator::LessEqual;
      if (std::ranges::find(a.duration_bounds, c, &DurationBound::comparator) != a.duration_bounds.end())
        fail(*b,
             fmt::format("a second {} bound on ?duration; expected one lower and one upper bound at most", b->head()));
      a.duration_bounds.push_back(DurationBound{c, expression(b->items[2], scope)});
    }
  }

  void timed_conditions(const SExpr& e, Action& a) { timed_condition_list(e, scope_of(a), a.conditions); }

  void timed_condition_list(const SExpr& e, const Scope& scope, std::vector<TimedCondition>& out) {
    if (e.is_list && e.items.empty()) return;
    if (e.head() == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) timed_condition_list(e.items[i], scope, out);
      return;
    }
    const auto [when, body] = time_spec(e, true);
    out.push_back(TimedCondition{when, condition(*body, scope)});
  }

  void timed_effects(const SExpr& e, Action& a) { timed_effects(e, scope_of(a), {}, a.effects); }

  void timed_effects(const SExpr& e, const Scope& scope, const EffectContext& context, std::vector<Effect>& out) {
    if (e.is_list && e.items.empty()) return;
    if (e.head() == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) timed_effects(e.items[i], scope, context, out);
      return;
    }
    if (e.head() == "forall") {
      forall_effect(e, scope, context, std::nullopt, out);
      return;
    }
    if (e.head() == "when") {
      if (e.items.size() != 3) fail(e, "expected (when (at start|at end CONDITION) (at start|at end EFFECT))");
      std::vector<TimedCondition> conditions;
      timed_condition_list(e.items[1], scope, conditions);
      std::vector<Effect> inside;
      timed_effects(e.items[2], scope, context, inside);
      for (auto& effect : inside) {
        for (const auto& c : conditions)
          // VAL would check a condition at start for an effect at end; MBA
          // checks a condition where its effect happens, and says so.
          if (c.when != effect.when)
            fail(e.items[1], fmt::format("a (when ...) whose condition is not at its effect's time ({}) is not "
                                         "supported; expected the condition {}",
                                         effect.when == TimeSpec::AtStart ? "at start" : "at end",
                                         effect.when == TimeSpec::AtStart ? "(at start ...)" : "(at end ...)"));
        const auto outer = effect.conditions.begin() + static_cast<std::ptrdiff_t>(context.conditions.size());
        std::vector<Condition> own;
        for (const auto& c : conditions) own.push_back(c.condition);
        effect.conditions.insert(outer, own.begin(), own.end());
        out.push_back(std::move(effect));
      }
      return;
    }
    const auto [when, body] = time_spec(e, false);
    effects(*body, when, scope, context, out);
  }

  // (forall (?x - t ...) EFFECT): the body sees the variables around it and
  // the new ones. `when` is the time of an effect inside (at ...), none while
  // the body may still say its own time.
  void forall_effect(const SExpr& e, const Scope& scope, const EffectContext& context, std::optional<TimeSpec> when,
                     std::vector<Effect>& out) {
    if (e.items.size() != 3 || !e.items[1].is_list) fail(e, "expected (forall (?VARIABLE - TYPE ...) EFFECT)");
    const std::vector<TypedName> variables = quantified_variables(e.items[1], "forall");
    std::vector<TypedName> visible = scope.variables != nullptr ? *scope.variables : std::vector<TypedName>{};
    visible.insert(visible.end(), variables.begin(), variables.end());
    Scope inner = scope;
    inner.variables = &visible;
    EffectContext deeper = context;
    deeper.variables.insert(deeper.variables.end(), variables.begin(), variables.end());
    if (when) {
      effects(e.items[2], *when, inner, deeper, out);
    } else {
      timed_effects(e.items[2], inner, deeper, out);
    }
  }

  static bool mentions_continuous_time(const SExpr& e) {
    if (!e.is_list) return e.is_symbol("#t");
    return std::ranges::any_of(e.items, [](const SExpr& item) { return mentions_continuous_time(item); });
  }

  std::pair<TimeSpec, const SExpr*> time_spec(const SExpr& e, bool condition_side) const {
    const char* expected =
        condition_side ? "(at start ...), (over all ...) or (at end ...)" : "(at start ...) or (at end ...)";
    if (!e.is_list || e.items.size() != 3) fail(e, fmt::format("expected {}", expected));
    if (e.items[0].is_symbol("at") && e.items[1].is_symbol("start")) return {TimeSpec::AtStart, &e.items[2]};
    if (e.items[0].is_symbol("at") && e.items[1].is_symbol("end")) return {TimeSpec::AtEnd, &e.items[2]};
    if (condition_side && e.items[0].is_symbol("over") && e.items[1].is_symbol("all"))
      return {TimeSpec::OverAll, &e.items[2]};
    // A continuous effect has no time of its own: say so, not that one is missing.
    if (!condition_side && mentions_continuous_time(e)) fail(e, "continuous effects (#t) are not supported");
    fail(e, fmt::format("expected {}", expected));
  }

  void effects(const SExpr& e, TimeSpec when, const Scope& scope, std::vector<Effect>& out) {
    effects(e, when, scope, {}, out);
  }

  void effects(const SExpr& e, TimeSpec when, const Scope& scope, const EffectContext& context,
               std::vector<Effect>& out) {
    if (!e.is_list) fail(e, "expected an effect");
    if (e.items.empty()) return;
    const std::string& head = e.head();
    if (head == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) effects(e.items[i], when, scope, context, out);
      return;
    }
    if (head == "forall") {
      forall_effect(e, scope, context, when, out);
      return;
    }
    if (head == "when") {
      if (e.items.size() != 3) fail(e, "expected (when CONDITION EFFECT)");
      EffectContext inner = context;
      // A conjunction is kept as its conjuncts, the form the writer prints.
      Condition c = condition(e.items[1], scope);
      if (c.kind == ConditionKind::And) {
        std::ranges::move(c.children, std::back_inserter(inner.conditions));
      } else {
        inner.conditions.push_back(std::move(c));
      }
      effects(e.items[2], when, scope, inner, out);
      return;
    }
    if (head == "at" && e.items.size() == 3 && (e.items[1].is_symbol("start") || e.items[1].is_symbol("end")))
      fail(e, "a timed effect belongs in a :durative-action");
    const auto effect = [&](EffectKind kind, Atom target, Expression value) {
      if (derived_names_.contains(target.name))
        fail(e, fmt::format("'{}' is a derived predicate: no effect may change it", target.name));
      out.push_back(Effect{when, kind, std::move(target), std::move(value), context.variables, context.conditions});
    };
    if (head == "not") {
      if (e.items.size() != 2) fail(e, "expected (not ATOM)");
      effect(EffectKind::Delete, atom(e.items[1], scope), {});
      return;
    }
    static const std::map<std::string, EffectKind, std::less<>> numeric = {{"assign", EffectKind::Assign},
                                                                           {"increase", EffectKind::Increase},
                                                                           {"decrease", EffectKind::Decrease},
                                                                           {"scale-up", EffectKind::ScaleUp},
                                                                           {"scale-down", EffectKind::ScaleDown}};
    if (const auto it = numeric.find(head); it != numeric.end()) {
      if (e.items.size() != 3) fail(e, fmt::format("expected ({} (FUNCTION ...) EXPRESSION)", head));
      if (e.items[2].is_symbol("#t") || (e.items[2].is_list && e.items[2].items.size() == 3 &&
                                         (e.items[2].items[1].is_symbol("#t") || e.items[2].items[2].is_symbol("#t"))))
        fail(e.items[2], "continuous effects (#t) are not supported");
      Expression target = expression(e.items[1], scope);
      if (target.kind != ExprKind::Fluent) fail(e.items[1], "expected a numeric fluent such as (battery ?r)");
      effect(it->second, target.fluent, expression(e.items[2], scope));
      return;
    }
    effect(EffectKind::Add, atom(e, scope), {});
  }

  Condition condition(const SExpr& e, const Scope& scope) {
    if (!e.is_list || e.items.empty()) fail(e, "expected a condition such as (at ?r ?p)");
    const std::string& head = e.head();
    if (head == "and") {
      Condition c{.kind = ConditionKind::And};
      for (std::size_t i = 1; i < e.items.size(); ++i) c.children.push_back(condition(e.items[i], scope));
      return c;
    }
    if (head == "or") {
      Condition c{.kind = ConditionKind::Or};
      for (std::size_t i = 1; i < e.items.size(); ++i) c.children.push_back(condition(e.items[i], scope));
      return c;
    }
    if (head == "imply") {
      if (e.items.size() != 3) fail(e, "expected (imply CONDITION CONDITION)");
      return Condition{.kind = ConditionKind::Imply,
                       .children = {condition(e.items[1], scope), condition(e.items[2], scope)}};
    }
    if (head == "exists" || head == "forall") return quantified(e, scope);
    if (head == "not") {
      if (e.items.size() != 2) fail(e, "expected (not CONDITION)");
      return Condition{.kind = ConditionKind::Not, .children = {condition(e.items[1], scope)}};
    }
    static const std::map<std::string, Comparator, std::less<>> comparators = {{"<", Comparator::Less},
                                                                               {"<=", Comparator::LessEqual},
                                                                               {"=", Comparator::Equal},
                                                                               {">=", Comparator::GreaterEqual},
                                                                               {">", Comparator::Greater}};
    if (const auto it = comparators.find(head); it != comparators.end()) {
      if (e.items.size() != 3) fail(e, fmt::format("expected ({} LEFT RIGHT)", head));
      const SExpr& left = e.items[1];
      const SExpr& right = e.items[2];
      const bool terms = head == "=" && left.is_atom() && right.is_atom() && !parse_number(left.atom) &&
                         !parse_number(right.atom) && left.atom != "?duration" && right.atom != "?duration";
      if (terms) {
        Condition c{.kind = ConditionKind::Equality};
        c.atom.name = std::string(1, '=');  // not = "=": GCC 12 warns falsely there (-Wrestrict, PR 105651)
        c.atom.args = {term(left, scope), term(right, scope)};
        return c;
      }
      return Condition{.kind = ConditionKind::Compare,
                       .comparator = it->second,
                       .sides = {expression(left, scope), expression(right, scope)}};
    }
    if (head == "at" && e.items.size() == 3 && (e.items[1].is_symbol("start") || e.items[1].is_symbol("end")))
      fail(e, "a timed condition belongs in a :durative-action's :condition");
    return Condition{.kind = ConditionKind::Atom, .atom = atom(e, scope)};
  }

  // (exists (?x - t ...) CONDITION) or (forall ...): the body sees the
  // variables around it and the quantified ones, even in a problem's goal.
  Condition quantified(const SExpr& e, const Scope& scope) {
    const std::string& head = e.head();
    if (e.items.size() != 3 || !e.items[1].is_list)
      fail(e, fmt::format("expected ({} (?VARIABLE - TYPE ...) CONDITION)", head));
    Condition c{.kind = head == "exists" ? ConditionKind::Exists : ConditionKind::Forall};
    c.variables = quantified_variables(e.items[1], head);
    std::vector<TypedName> visible = scope.variables != nullptr ? *scope.variables : std::vector<TypedName>{};
    visible.insert(visible.end(), c.variables.begin(), c.variables.end());
    Scope inner = scope;
    inner.variables = &visible;
    inner.ground = false;
    c.children.push_back(condition(e.items[2], inner));
    return c;
  }

  std::vector<TypedName> quantified_variables(const SExpr& list, const std::string& head) {
    std::vector<TypedName> variables = typed_list(list, 0, true);
    if (variables.empty()) fail(list, fmt::format("({} ...) quantifies over no variable", head));
    for (const auto& v : variables)
      if (v.name[0] != '?') fail(list, fmt::format("expected a variable such as ?x, found '{}'", v.name));
    return variables;
  }

  Atom atom(const SExpr& e, const Scope& scope) {
    if (!e.is_list || e.items.empty()) fail(e, "expected an atom such as (at ?r ?p)");
    Atom a;
    a.name = symbol(e.items[0], "a predicate name");
    const auto it = predicates_.find(a.name);
    if (it == predicates_.end()) fail(e.items[0], fmt::format("predicate '{}' is not declared", a.name));
    arguments(e, it->second, scope, a);
    return a;
  }

  void arguments(const SExpr& e, const Skeleton& skeleton, const Scope& scope, Atom& a) {
    if (e.items.size() - 1 != skeleton.parameters.size())
      fail(e,
           fmt::format("'{}' takes {} argument(s), found {}", a.name, skeleton.parameters.size(), e.items.size() - 1));
    for (std::size_t i = 1; i < e.items.size(); ++i) {
      a.args.push_back(term(e.items[i], scope));
      const std::string type = type_of(a.args.back(), scope);
      const std::string& wanted = skeleton.parameters[i - 1].type;
      if (!type.empty() && !is_subtype(type, wanted))
        fail(e.items[i], fmt::format("'{}' is a {}, but '{}' wants a {} here", a.args.back(), type, a.name, wanted));
    }
  }

  std::string type_of(const std::string& name, const Scope& scope) const {
    if (!name.empty() && name[0] == '?') {
      // The innermost: a quantifier's variable may shadow a parameter.
      for (auto v = scope.variables->rbegin(); v != scope.variables->rend(); ++v)
        if (v->name == name) return v->type;
      return {};
    }
    const auto it = objects_.find(name);
    return it == objects_.end() ? std::string{} : it->second;
  }

  bool is_subtype(const std::string& type, const std::string& ancestor) const {
    return pddl::is_subtype(domain_ != nullptr ? domain_->types : types_, type, ancestor);
  }

  std::string term(const SExpr& e, const Scope& scope) const {
    const std::string name = symbol(e, "a variable or an object");
    if (name[0] == '?') {
      if (scope.ground) fail(e, fmt::format("variable '{}' in a problem; expected an object", name));
      if (scope.variables == nullptr ||
          std::ranges::find(*scope.variables, name, &TypedName::name) == scope.variables->end())
        fail(e, fmt::format("'{}' is not a parameter of this action", name));
      return name;
    }
    if (!objects_.contains(name))
      fail(e, fmt::format("'{}' is not a declared {}", name, scope.ground ? "object or constant" : "constant"));
    return name;
  }

  Expression expression(const SExpr& e, const Scope& scope) {
    if (e.is_atom()) {
      if (const auto value = parse_number(e.atom)) return Expression{.kind = ExprKind::Number, .value = *value};
      if (e.atom == "?duration") {
        if (!scope.duration_allowed) fail(e, "?duration is not allowed here");
        return Expression{.kind = ExprKind::Duration};
      }
      if (e.atom == "total-time") {
        if (!scope.total_time_allowed) fail(e, "total-time is allowed only in a :metric");
        return Expression{.kind = ExprKind::TotalTime};
      }
      if (e.atom == "#t") fail(e, "continuous effects (#t) are not supported");
      // PDDL 2.1 lets a function without parameters go without its
      // parentheses: (increase total-fuel-used 3), as zenotravel has it.
      if (const auto it = functions_.find(e.atom); it != functions_.end() && it->second.parameters.empty()) {
        Expression f{.kind = ExprKind::Fluent};
        f.fluent.name = e.atom;
        return f;
      }
      fail(e, fmt::format("expected a number or a (function ...), found '{}'", e.atom));
    }
    if (e.items.empty()) fail(e, "expected a numeric expression, found ()");
    const std::string& head = e.head();
    static const std::map<std::string, ExprKind, std::less<>> operators = {
        {"+", ExprKind::Add}, {"-", ExprKind::Sub}, {"*", ExprKind::Mul}, {"/", ExprKind::Div}};
    if (const auto it = operators.find(head); it != operators.end()) {
      if (head == "-" && e.items.size() == 2)
        return Expression{.kind = ExprKind::Neg, .operands = {expression(e.items[1], scope)}};
      if (e.items.size() != 3) fail(e, fmt::format("expected ({} LEFT RIGHT)", head));
      return Expression{.kind = it->second, .operands = {expression(e.items[1], scope), expression(e.items[2], scope)}};
    }
    if (head == "total-time" && e.items.size() == 1) {
      if (!scope.total_time_allowed) fail(e, "total-time is allowed only in a :metric");
      return Expression{.kind = ExprKind::TotalTime};
    }
    if (head == "is-violated") fail(e, "preferences (is-violated) are not supported");
    if (head.empty()) fail(e, "expected a numeric expression such as (distance ?a ?b)");
    const auto it = functions_.find(head);
    if (it == functions_.end()) fail(e.items[0], fmt::format("function '{}' is not declared", head));
    Expression f{.kind = ExprKind::Fluent};
    f.fluent.name = head;
    arguments(e, it->second, scope, f.fluent);
    return f;
  }

  void init_item(const SExpr& e, Problem& p) {
    const Scope ground{.ground = true};
    if (!e.is_list || e.items.empty()) fail(e, "expected an initial fact such as (at r1 p1)");
    const std::string& head = e.head();
    if (head == "=") {
      if (e.items.size() != 3) fail(e, "expected (= (FUNCTION ...) NUMBER)");
      Expression f = expression(e.items[1], ground);
      if (f.kind != ExprKind::Fluent) fail(e.items[1], "expected a function such as (distance p1 p2)");
      const auto value = e.items[2].is_atom() ? parse_number(e.items[2].atom) : std::nullopt;
      if (!value) fail(e.items[2], "expected a number");
      if (std::ranges::find(p.init_values, f.fluent, &FluentValue::fluent) != p.init_values.end())
        fail(e, "this function is given a value twice");
      p.init_values.push_back(FluentValue{f.fluent, *value});
      return;
    }
    // (at TIME LITERAL): a predicate's arguments are never lists, so this is
    // a timed literal even where the domain has a predicate `at`.
    if (head == "at" && e.items.size() == 3 && e.items[1].is_atom() && e.items[2].is_list) {
      TimedLiteral til;
      const auto time = parse_number(e.items[1].atom);
      if (!time) fail(e.items[1], "expected the time of a timed initial literal, a finite number");
      til.time = *time;
      if (til.time < 0) fail(e.items[1], "a timed initial literal cannot happen before time 0");
      const SExpr* literal = &e.items[2];
      if (literal->head() == "not") {
        if (literal->items.size() != 2) fail(*literal, "expected (not ATOM)");
        til.positive = false;
        literal = &literal->items[1];
      }
      til.atom = atom(*literal, ground);
      if (domain_->is_derived(til.atom.name))
        fail(*literal, fmt::format("'{}' is a derived predicate: a timed literal cannot set it", til.atom.name));
      p.timed_literals.push_back(std::move(til));
      return;
    }
    if (head == "not") fail(e, "the initial state lists true facts only; (not ...) is not expected here");
    p.init.push_back(atom(e, ground));
    if (domain_->is_derived(p.init.back().name))
      fail(e, fmt::format("'{}' is a derived predicate: its rules, not the initial state, say where it holds",
                          p.init.back().name));
  }

  const std::string& file_;
  std::vector<SExpr> top_;
  const Domain* domain_ = nullptr;
  std::vector<TypedName> types_;
  std::map<std::string, Skeleton, std::less<>> predicates_;
  std::map<std::string, Skeleton, std::less<>> functions_;
  std::set<std::string, std::less<>> derived_names_;
  std::vector<const SExpr*> derived_sections_;
  std::map<std::string, std::string, std::less<>> objects_;  // name -> type
};

}  // namespace

Domain parse_domain(std::string_view text, const std::string& file) { return Parser(file).domain(text); }

Problem parse_problem(std::string_view text, const std::string& file, const Domain& domain) {
  return Parser(file).problem(text, domain);
}

std::string read_text_file(const std::filesystem::path& path) {
  try {
    return mba::read_text_file(path);
  } catch (const FileError& e) {
    throw SyntaxError(path.string(), 0, 0, e.reason());
  }
}

Domain load_domain(const std::filesystem::path& path) { return parse_domain(read_text_file(path), path.string()); }

Problem load_problem(const std::filesystem::path& path, const Domain& domain) {
  return parse_problem(read_text_file(path), path.string(), domain);
}

}  // namespace mba::pddl
