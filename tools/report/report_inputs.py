"""The inputs section of `spinfin report DIR`: vehicle, scenario, parameters with their values or
distributions, design, seeds, algorithm, as tables (from the resolved study or optimization)."""
from html_page import esc, number, pairs, para, table

VEHICLE_KEYS = ("base_radius_m", "half_angle_deg", "bluntness", "fin_count", "cg_from_nose_calibers",
                "cg_offset_y_m", "cg_offset_y_over_d", "principal_axis_tilt_deg", "trim_angle_deg", "mass_kg")
SCENARIO_KEYS = (("initial", ("altitude_m", "speed_m_s", "flight_path_angle_deg", "spin_hz", "cant_deg", "alpha_total_deg")),
                 ("control", ("enabled", "cant_limit_deg")), ("stop", ("max_time_s", "altitude_floor_m")),
                 ("aero", ("model", "fins")), ("atmosphere", ("model",)))


def text_of(value):
    if isinstance(value, (list, tuple)):
        return ", ".join(text_of(v) for v in value)
    if isinstance(value, dict):
        return ", ".join(f"{k} {text_of(v)}" for k, v in value.items())
    return number(value)


def distribution_text(d):
    kind = d.get("type", "?")
    rest = {k: v for k, v in d.items() if k != "type"}
    return f"{kind} " + ", ".join(f"{k} {number(v)}" for k, v in rest.items())


def parameter_rows(parameters):
    rows = []
    for p in parameters:
        if not isinstance(p, dict):
            continue
        name = p.get("name") or p.get("path", "")
        if "values" in p:
            spread = "values " + text_of(p["values"])
        elif "distribution" in p:
            spread = distribution_text(p["distribution"])
        elif "min" in p or "max" in p:
            spread = f"{number(p.get('min', '?'))} to {number(p.get('max', '?'))}"
        else:
            spread = text_of({k: v for k, v in p.items() if k not in ("name", "path")})
        if "nominal" in p:
            spread += f" (nominal {number(p['nominal'])})"
        rows.append([name, p.get("path", ""), spread])
    return rows


def base_section(base):
    """The vehicle and the scenario the study or optimization starts from."""
    if not isinstance(base, dict):
        return ""
    out = []
    scenario = base if "vehicle" in base else None
    vehicle = base.get("vehicle", base) if isinstance(base.get("vehicle", base), dict) else {}
    if scenario and scenario.get("description"):
        out.append(para("Scenario: " + scenario["description"]))
    if vehicle.get("description"):
        out.append(para("Vehicle: " + vehicle["description"]))
    rows = [[f"vehicle.{k}", number(vehicle[k])] for k in VEHICLE_KEYS if k in vehicle]
    fins = vehicle.get("fins")
    if isinstance(fins, list) and fins:
        rows.append(["vehicle.fins", f"{len(fins)} fins"])
    if scenario:
        for group, keys in SCENARIO_KEYS:
            part = scenario.get(group) or {}
            rows += [[f"{group}.{k}", number(part[k])] for k in keys if isinstance(part, dict) and k in part]
    if not scenario and not vehicle.get("description"):  # a non-flight kind: its base as given
        rows = [[k, text_of(v)] for k, v in base.items() if not isinstance(v, (dict, list))]
    if rows:
        out.append(pairs(rows))
    return "".join(out)


def study_inputs(spec):
    out = [para(f"Kind: {spec.get('kind', '?')}.")]
    out.append(base_section(spec.get("base")))
    params = parameter_rows(spec.get("parameters", []))
    design = spec.get("design") or {}
    if params:
        out.append("<h3>Parameters</h3>\n" + table(["name", "JSON path", "values or distribution"], params))
    out.append("<h3>Design</h3>\n" + design_table(design))
    inner = design.get("inner")
    if isinstance(inner, dict):
        out.append("<h3>Inner design (per outer point)</h3>\n" + design_table(inner))
        inner_params = parameter_rows(inner.get("parameters", []))
        if inner_params:
            out.append(table(["name", "JSON path", "distribution"], inner_params))
    if spec.get("outputs"):
        out.append(para("Outputs: " + ", ".join(spec["outputs"]) + "."))
    return "".join(out)


def design_table(design):
    rows = [[k, text_of(v)] for k, v in design.items() if k not in ("inner", "parameters")]
    return pairs(rows) if rows else para("grid (every combination of the values)")


def optimization_inputs(spec, record):
    out = [para(f"Kind: {spec.get('kind', '?')}.")]
    out.append(base_section(spec.get("base")))
    variables = [[v.get("name") or v.get("path", ""), v.get("path", ""), number(v.get("min", "?")),
                  number(v.get("max", "?")), number(v.get("initial", "—"))]
                 for v in spec.get("variables", []) if isinstance(v, dict)]
    if variables:
        out.append("<h3>Design variables</h3>\n" + table(["name", "JSON path", "min", "max", "initial"], variables))
    objective = spec.get("objective") or {}
    out.append("<h3>Objective and constraints</h3>\n" + para("Objective: " + text_of(objective) + "."))
    constraints = [[text_of(c)] for c in spec.get("constraints", []) if isinstance(c, dict)]
    if constraints:
        out.append(table(["constraint"], constraints))
    samples = spec.get("samples") or {}
    if samples:
        out.append("<h3>Sample set (the asymmetries each design is flown over)</h3>\n")
        out.append(table(["name", "JSON path", "distribution"], parameter_rows(samples.get("parameters", []))))
        out.append(design_table(samples.get("design") or {}))
    rows = []
    algorithm = spec.get("algorithm")
    rows.append(["algorithm", text_of(algorithm) if algorithm is not None else "—"])
    for key in ("stop", "chance", "multistart", "cases"):
        if key in spec:
            rows.append([key, text_of(spec[key])])
    if "sample_seed" in record:
        rows.append(["sample seed", number(record["sample_seed"])])
    for s in record.get("starts", []):
        rows.append([f"start {s.get('start')}", "initial " + text_of(s.get("initial", {})) +
                     f"; NLopt seed {s.get('nlopt_seed')}"])
    out.append("<h3>Algorithm and seeds</h3>\n" + pairs(rows))
    return "".join(out)


def escaped_list(items):
    return ", ".join(esc(i) for i in items)
