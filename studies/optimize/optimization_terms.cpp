// "objective" and "constraints" of an optimization file: which output, aggregated how over the
// sample set ("worst" resolved by the direction it is used in), and the bounds.
#include <cmath>

#include "studies/optimize/optimization_parts.hpp"
#include "studies/output/csv.hpp"
#include "studies/scenario/vehicle_json.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

namespace {

const std::vector<std::string> kAggregates = {"worst", "mean", "min", "max", "quantile"};
const std::vector<std::string> kDesignOutputs = {"fin_area_m2", "fin_area_fraction"};

std::string aggregate_name(Aggregate a) {
  switch (a) {
    case Aggregate::min: return "min";
    case Aggregate::max: return "max";
    case Aggregate::mean: return "mean";
    case Aggregate::quantile: return "quantile";
  }
  return "max";
}

// The term named by `output_key` in `j`, aggregated as j says; `worst_is_low`: the bad end of
// the output is its low end (a maximised objective, a lower bound).
std::size_t add_term(const nlohmann::json& j, const std::string& ptr, const std::string& output_key, bool worst_is_low,
                     OptimizationSpec& s) {
  Term t;
  t.low_is_bad = worst_is_low;
  const std::string out_ptr = pointer_join(ptr, output_key);
  t.output = string_at(j[output_key], out_ptr);
  std::vector<std::string> names = kDesignOutputs;
  const auto outputs = s.evaluator->outputs();
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    names.push_back(outputs[k].name);
    if (outputs[k].name == t.output) t.output_index = k;
  }
  if (t.output == kDesignOutputs[0]) t.design = DesignOutput::fin_area_m2;
  if (t.output == kDesignOutputs[1]) t.design = DesignOutput::fin_area_fraction;
  if (std::find(names.begin(), names.end(), t.output) == names.end())
    throw SpecError(out_ptr, "kind '" + s.kind + "' has no output '" + t.output + "' (closest: '" +
                                 closest(t.output, names) + "'; design outputs: fin_area_m2, fin_area_fraction)", &j[output_key]);
  if (t.design == DesignOutput::none && outputs[t.output_index].status)
    throw SpecError(out_ptr, "'" + t.output + "' is a status (the validity of an outcome, not a number): name the "
                             "output it qualifies", &j[output_key]);
  if (t.design != DesignOutput::none) {
    try {
      (void)design_output_value(t.design, s.base);
    } catch (const std::invalid_argument& e) {
      throw SpecError(out_ptr, t.output + " needs a vehicle description with fins at /base/vehicle: " + e.what());
    }
  }
  const std::string agg = j.contains("aggregate") ? string_at(j["aggregate"], pointer_join(ptr, "aggregate")) : "worst";
  if (std::find(kAggregates.begin(), kAggregates.end(), agg) == kAggregates.end())
    throw SpecError(pointer_join(ptr, "aggregate"), "unknown aggregate '" + agg + "' (closest: '" + closest(agg, kAggregates) +
                                                        "'; allowed: worst, mean, min, max, quantile)", &j["aggregate"]);
  t.aggregate = agg == "worst" ? (worst_is_low ? Aggregate::min : Aggregate::max)
                : agg == "mean" ? Aggregate::mean
                : agg == "min"  ? Aggregate::min
                : agg == "max"  ? Aggregate::max
                                : Aggregate::quantile;
  if (t.aggregate == Aggregate::quantile) {
    t.quantile = number_at(require_key(j, "quantile", ptr), pointer_join(ptr, "quantile"));
    if (t.quantile < 0 || t.quantile > 1) throw SpecError(pointer_join(ptr, "quantile"), "must lie in [0, 1]", &j["quantile"]);
  } else if (j.contains("quantile")) {
    throw SpecError(pointer_join(ptr, "quantile"), "'quantile' goes with \"aggregate\": \"quantile\" only");
  }
  if (t.design != DesignOutput::none || !s.samples) {
    t.column = t.output;  // one value per candidate: nothing to aggregate
  } else if (t.aggregate == Aggregate::quantile) {
    t.column = "q";
    append_number(t.column, 100 * t.quantile);
    t.column += "_" + t.output;
  } else {
    t.column = aggregate_name(t.aggregate) + "_" + t.output;
  }
  for (std::size_t k = 0; k < s.terms.size(); ++k)
    if (s.terms[k].column == t.column) return k;
  s.terms.push_back(t);
  return s.terms.size() - 1;
}

}  // namespace

double design_output_value(DesignOutput d, const nlohmann::json& candidate) {
  if (!candidate.is_object() || !candidate.contains("vehicle") || !candidate["vehicle"].is_object())
    throw std::invalid_argument("the document has no vehicle object");
  const VehicleSpec v = parse_vehicle(candidate["vehicle"]);
  if (v.fins.fins.empty()) throw std::invalid_argument("the vehicle has no fins");
  double fraction = 0.0;
  for (const auto& f : v.fins.fins) fraction += f.area_fraction;
  const double rb = v.geometry.base_radius;
  return d == DesignOutput::fin_area_fraction ? fraction : fraction * M_PI * rb * rb;
}

void parse_terms(const nlohmann::json& doc, OptimizationSpec& s) {
  const nlohmann::json& o = require_object(require_key(doc, "objective", ""), "/objective");
  allow_only(o, "/objective", {"minimize", "maximize", "aggregate", "quantile"});
  if (o.contains("minimize") == o.contains("maximize"))
    throw SpecError("/objective", "give exactly one of 'minimize' and 'maximize' (an output name)", &o);
  s.settings.objective.maximize = o.contains("maximize");
  const bool max = s.settings.objective.maximize;
  s.settings.objective.metric = add_term(o, "/objective", max ? "maximize" : "minimize", max, s);
  if (!doc.contains("constraints")) return;
  const nlohmann::json& cs = doc["constraints"];
  if (!cs.is_array()) throw SpecError("/constraints", "must be an array", &cs);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string ptr = pointer_join("/constraints", i);
    const nlohmann::json& c = require_object(cs[i], ptr);
    allow_only(c, ptr, {"output", "min", "max", "aggregate", "quantile", "scale", "probability_max", "confidence", "over"});
    require_key(c, "output", ptr);
    if (c.contains("over")) {
      s.settings.constraints.push_back(parse_worst_case_constraint(c, ptr, s));
      continue;
    }
    if (c.contains("probability_max") || c.contains("confidence")) {
      s.settings.constraints.push_back(parse_chance_constraint(c, ptr, s));
      continue;
    }
    if (c.contains("min") == c.contains("max"))
      throw SpecError(ptr, "give exactly one of 'min' (output >= min) and 'max' (output <= max)", &c);
    MetricBound b;
    b.lower = c.contains("min");
    b.bound = number_at(c[b.lower ? "min" : "max"], pointer_join(ptr, b.lower ? "min" : "max"));
    b.scale = b.bound != 0 ? std::fabs(b.bound) : 1.0;
    if (c.contains("scale")) {
      b.scale = number_at(c["scale"], pointer_join(ptr, "scale"));
      if (!(b.scale > 0)) throw SpecError(pointer_join(ptr, "scale"), "must be positive", &c["scale"]);
    }
    b.metric = add_term(c, ptr, "output", b.lower, s);
    s.settings.constraints.push_back(b);
  }
}

void resolved_terms(const OptimizationSpec& s, const nlohmann::json&, nlohmann::json& r) {
  const auto term_json = [&](std::size_t k) {
    const Term& t = s.terms[k];
    nlohmann::json j = {{"output", t.output}, {"column", t.column}};
    if (t.worst_case) {
      j["over"] = "worst_case";
      return j;
    }
    if (t.chance) {
      j["probability_max"] = t.chance->probability_max;
      j["confidence"] = t.chance->confidence;
      return j;
    }
    if (t.design == DesignOutput::none && s.samples) {
      j["aggregate"] = aggregate_name(t.aggregate);
      if (t.aggregate == Aggregate::quantile) j["quantile"] = t.quantile;
    }
    return j;
  };
  r["objective"] = term_json(s.settings.objective.metric);
  r["objective"]["sense"] = s.settings.objective.maximize ? "maximize" : "minimize";
  r["constraints"] = nlohmann::json::array();
  for (const MetricBound& b : s.settings.constraints) {
    nlohmann::json j = term_json(b.metric);
    const auto& chance = s.terms[b.metric].chance;
    if (!chance || !chance->boolean) j[b.lower ? "min" : "max"] = b.bound;  // a true/false output fails when true
    j["scale"] = b.scale;
    r["constraints"].push_back(std::move(j));
  }
}

}  // namespace spinfin::studies
