// gaitcont.Params: parameter sets from a file, a dict or keyword overrides; gaitcont.models(),
// gaitcont.load_plugin().
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bindings.h"
#include "gaitcont/io/parameter_settings.h"
#include "gaitcont/models.h"
#include "gaitcont/plugin.h"

namespace gaitcont::python {

namespace {

std::string KnownNames(const ReturnMap& map) {
  std::string out;
  for (const auto& p : map.parameter_info()) out += (out.empty() ? "" : ", ") + p.name;
  for (const auto& c : map.choice_info()) out += ", " + c.name;
  return out;
}

const ParameterInfo* FindParameter(const std::vector<ParameterInfo>& infos, const std::string& n) {
  for (const auto& p : infos) {
    if (p.name == n) return &p;
  }
  return nullptr;
}

const ChoiceInfo* FindChoice(const std::vector<ChoiceInfo>& infos, const std::string& n) {
  for (const auto& c : infos) {
    if (c.name == n) return &c;
  }
  return nullptr;
}

std::string Repr(const py::handle& value) {
  return fmt::format("{} {}", std::string(py::str(value.get_type().attr("__name__"))),
                     std::string(py::repr(value)));
}

// Applies {name: value} to the map, validated as a whole (the map is unchanged on error).
// `where` prefixes the messages ("" or the file's name).
void ApplyDict(const py::dict& d, ReturnMap* map, const std::string& where) {
  const auto infos = map->parameter_info();
  const auto choices = map->choice_info();
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& [k, v] : d) {
    if (!py::isinstance<py::str>(k)) {
      throw std::invalid_argument(
          fmt::format("{}parameter names must be strings, not {}", where, Repr(k)));
    }
    const std::string key = k.cast<std::string>();
    if (key == "model") continue;  // checked by the caller
    if (const ParameterInfo* p = FindParameter(infos, key)) {
      // bool is an int in Python; a parameter given as True is a mistake, not 1.
      double x = 0.0;
      std::string why;
      if (!AsNumber(v, &x, &why)) {
        throw std::invalid_argument(fmt::format("{}parameter {} must be a number ({}), not {}: {}",
                                                where, key, p->unit, why, Repr(v)));
      }
      if (!p->Admits(x)) {
        throw std::invalid_argument(fmt::format("{}parameter {} = {} is out of range: allowed {}",
                                                where, key, FormatDouble(x), p->RangeText()));
      }
      values.emplace_back(key, x);
    } else if (const ChoiceInfo* c = FindChoice(choices, key)) {
      std::string allowed;
      for (const auto& a : c->values) allowed += (allowed.empty() ? "" : ", ") + a;
      if (!py::isinstance<py::str>(v)) {
        throw std::invalid_argument(fmt::format("{}parameter {} must be a name (one of {}), not {}",
                                                where, key, allowed, Repr(v)));
      }
      const std::string value = v.cast<std::string>();
      if (std::find(c->values.begin(), c->values.end(), value) == c->values.end()) {
        throw std::invalid_argument(fmt::format("{}parameter {} = '{}' is not allowed: one of {}",
                                                where, key, value, allowed));
      }
      names.emplace_back(key, value);
    } else {
      throw std::invalid_argument(fmt::format("{}unknown parameter '{}' for model {}: known are {}",
                                              where, key, map->model_name(), KnownNames(*map)));
    }
  }
  map->SetParameters(values, names);  // checks the set as a whole (e.g. R < a + b)
}

// A `model` key among the values to set on existing Params: allowed only naming the
// Params' own model (a model is chosen when Params are made, not changed later).
void CheckSameModel(const py::dict& d, const ReturnMap& map) {
  if (!d.contains("model")) return;
  const py::object m = d["model"];
  if (py::isinstance<py::str>(m) && m.cast<std::string>() == map.model_name()) return;
  throw std::invalid_argument(
      fmt::format("model: {} cannot change the model of Params for '{}' (make new ones: "
                  "gaitcont.Params(model=...))",
                  Repr(m), map.model_name()));
}

bool IsPath(const py::object& o) {
  return py::isinstance<py::str>(o) ||
         py::isinstance(o, py::module_::import("os").attr("PathLike"));
}

std::string ModelName(const py::object& model) {
  if (model.is_none()) return {};
  if (!py::isinstance<py::str>(model)) {
    throw std::invalid_argument(fmt::format("model: must be a model name, not {}", Repr(model)));
  }
  return model.cast<std::string>();
}

Params FromFile(const std::string& path, const std::string& model) {
  const ParameterSettings s = ReadParameterFile(path, model);  // names the key and the file
  Params p(MakeReturnMap(s.model));
  ApplySettings(s, p.map.get());
  return p;
}

Params FromDict(const py::dict& d, const std::string& model) {
  std::string name = model;
  if (d.contains("model")) {
    const py::object m = d["model"];
    const std::string file_model = ModelName(m);
    if (!name.empty() && file_model != name) {
      throw std::invalid_argument(
          fmt::format("model: the dict is for model '{}', not '{}'", file_model, name));
    }
    name = file_model;
  }
  Params p(MakeReturnMap(name.empty() ? std::string(kDefaultModel) : name));
  ApplyDict(d, p.map.get(), "");
  return p;
}

// {'model': name, name: value, ...}: what to_dict gives and Params(d) reads back.
py::dict WithModel(const Params& p) {
  py::dict d;
  d["model"] = std::string(p.map->model_name());
  for (const auto& [k, v] : ParamsDict(*p.map)) d[k] = v;
  return d;
}

}  // namespace

Params ResolveParams(const py::object& source, const py::object& model,
                     const py::object& overrides) {
  const std::string name = ModelName(model);
  Params p;
  if (source.is_none()) {
    p = Params(MakeReturnMap(name.empty() ? std::string(kDefaultModel) : name));
  } else if (py::isinstance<Params>(source)) {
    p = source.cast<const Params&>();
    if (!name.empty() && name != p.map->model_name()) {
      throw std::invalid_argument(fmt::format("model: the parameters are for model '{}', not '{}'",
                                              p.map->model_name(), name));
    }
  } else if (py::isinstance<py::dict>(source)) {
    p = FromDict(source.cast<py::dict>(), name);
  } else if (IsPath(source)) {
    p = FromFile(py::str(py::module_::import("os").attr("fspath")(source)).cast<std::string>(),
                 name);
  } else {
    throw std::invalid_argument(fmt::format(
        "params: expected None, a gaitcont.Params, a dict or a file path, not {}", Repr(source)));
  }
  if (!overrides.is_none()) {
    if (!py::isinstance<py::dict>(overrides)) {
      throw std::invalid_argument(
          fmt::format("set: expected a dict of parameter overrides, not {}", Repr(overrides)));
    }
    const py::dict d = overrides.cast<py::dict>();
    CheckSameModel(d, *p.map);  // `set` changes values, not the model
    ApplyDict(d, p.map.get(), "");
  }
  return p;
}

void BindParams(py::module_& m) {
  py::class_<Params>(m, "Params", R"doc(
A validated parameter set of one model (Table I for the default model torso_biped).

Params(source=None, *, model=None, **overrides)
    source: None (the model's defaults), a dict {name: value} (optionally with 'model'),
            a path of a YAML parameter file (as `gaitcont --params`), or another Params.
    overrides: parameters set on top, e.g. Params(psi=0.1, R=0.35).
Numeric parameters take numbers, choices (e.g. control) names. Unknown names, wrong types,
out-of-range values, malformed or missing files raise ValueError naming the field.

p['psi'] / p.psi read a value; p['psi'] = 0.1 sets one (validated, p unchanged on error);
p.replace(**overrides) returns a modified copy; p.to_dict() gives {name: value}.
)doc")
      .def(py::init([](const py::object& source, const py::object& model, const py::kwargs& kw) {
             return ResolveParams(source, model,
                                  kw.size() == 0 ? py::object(py::none()) : py::dict(kw));
           }),
           py::arg("source") = py::none(), py::kw_only(), py::arg("model") = py::none())
      .def_static(
          "from_file",
          [](const py::object& path, const py::object& model, const py::kwargs& kw) {
            if (!IsPath(path)) {
              throw std::invalid_argument(
                  fmt::format("path: expected a file path, not {}", Repr(path)));
            }
            return ResolveParams(path, model,
                                 kw.size() == 0 ? py::object(py::none()) : py::dict(kw));
          },
          py::arg("path"), py::kw_only(), py::arg("model") = py::none(),
          "Reads a YAML parameter file (every required key given); keyword overrides on top.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const py::object& model, const py::kwargs& kw) {
            return ResolveParams(d, model, kw.size() == 0 ? py::object(py::none()) : py::dict(kw));
          },
          py::arg("values"), py::kw_only(), py::arg("model") = py::none(),
          "The model's defaults with the dict's values (and keyword overrides) set on top.")
      .def_property_readonly(
          "model", [](const Params& p) { return std::string(p.map->model_name()); },
          "The model's name.")
      .def_property_readonly(
          "names",
          [](const Params& p) {
            std::vector<std::string> out;
            for (const auto& i : p.map->parameter_info()) out.push_back(i.name);
            for (const auto& c : p.map->choice_info()) out.push_back(c.name);
            return out;
          },
          "Names of the numeric parameters, then of the choices.")
      .def(
          "to_dict", [](const Params& p) { return WithModel(p); },
          "The parameters as {'model': name, name: value, ...} (a plain dict; Params(d) reads it "
          "back, for any model).")
      .def("keys", [](const Params& p) { return ParamsDict(*p.map).attr("keys")(); })
      // Pickled as its dict (multiprocessing sends Params to its workers this way), with the
      // plugin that added its model: a fresh worker (a spawned process) loads it first.
      .def(py::pickle(
          [](const Params& p) {
            py::dict state;
            state["params"] = WithModel(p);
            const ModelInfo info = FindModel(p.map->model_name());
            state["plugin"] = info.origin == "built-in" ? py::object(py::none())
                                                        : py::object(py::str(info.origin));
            return state;
          },
          [](const py::dict& state) {
            if (!state.contains("params")) {
              return ResolveParams(state, py::none(), py::none());  // the dict alone
            }
            if (!state["plugin"].is_none()) LoadPlugin(state["plugin"].cast<std::string>());
            return ResolveParams(state["params"], py::none(), py::none());
          }))
      .def(
          "info",
          [](const Params& p) {
            py::list out;
            for (const auto& i : p.map->parameter_info()) {
              py::dict d;
              d["name"] = i.name;
              d["unit"] = i.unit;
              d["description"] = i.description;
              d["default"] = i.default_value;
              d["range"] = i.RangeText();
              d["required"] = i.required;
              d["value"] = p.map->GetParameter(i.name);
              out.append(d);
            }
            for (const auto& c : p.map->choice_info()) {
              py::dict d;
              d["name"] = c.name;
              d["description"] = c.description;
              d["values"] = c.values;
              d["default"] = c.values.front();
              d["value"] = p.map->GetChoice(c.name);
              out.append(d);
            }
            return out;
          },
          "One dict per parameter: name, unit, description, default, range, value.")
      .def(
          "replace",
          [](const Params& p, const py::kwargs& kw) {
            CheckSameModel(py::dict(kw), *p.map);
            Params q = p;
            ApplyDict(py::dict(kw), q.map.get(), "");
            return q;
          },
          "A copy with the keyword arguments set (validated as a whole).")
      .def("copy", [](const Params& p) { return Params(p); })
      .def("__copy__", [](const Params& p) { return Params(p); })
      .def("__deepcopy__", [](const Params& p, const py::object&) { return Params(p); })
      .def("__getitem__",
           [](const Params& p, const std::string& name) -> py::object {
             const py::dict d = ParamsDict(*p.map);
             if (!d.contains(name)) throw py::key_error(name);
             return d[py::str(name)];
           })
      .def("__setitem__",
           [](Params& p, const std::string& name, const py::object& value) {
             py::dict d;
             d[py::str(name)] = value;
             CheckSameModel(d, *p.map);
             ApplyDict(d, p.map.get(), "");
           })
      .def("__getattr__",
           [](const Params& p, const std::string& name) -> py::object {
             const py::dict d = ParamsDict(*p.map);
             if (!d.contains(name)) {
               throw py::attribute_error(fmt::format("Params has no parameter '{}'", name));
             }
             return d[py::str(name)];
           })
      .def("__contains__",
           [](const Params& p, const std::string& name) {
             return ParamsDict(*p.map).contains(name);
           })
      .def("__iter__", [](const Params& p) { return py::iter(ParamsDict(*p.map)); })
      .def("__len__", [](const Params& p) { return py::len(ParamsDict(*p.map)); })
      .def("__eq__",
           [](const Params& p, const py::object& other) {
             if (!py::isinstance<Params>(other)) return false;
             const Params& q = other.cast<const Params&>();
             return p.map->model_name() == q.map->model_name() &&
                    ParamsDict(*p.map).equal(ParamsDict(*q.map));
           })
      .def("__repr__", [](const Params& p) {
        std::string out = fmt::format("gaitcont.Params(model='{}'", p.map->model_name());
        for (const auto& i : p.map->parameter_info())
          out += fmt::format(", {}={}", i.name, FormatDouble(p.map->GetParameter(i.name)));
        for (const auto& c : p.map->choice_info())
          out += fmt::format(", {}='{}'", c.name, p.map->GetChoice(c.name));
        return out + ")";
      });

  m.def(
      "models",
      [] {
        py::list out;
        for (const auto& info : ListModels()) {
          py::dict d;
          d["name"] = info.name;
          d["description"] = info.description;
          d["section"] = info.section;
          d["section_names"] = info.section_names;
          py::list params;
          for (const auto& p : info.parameters) params.append(p.name);
          for (const auto& c : info.choices) params.append(c.name);
          d["parameters"] = params;
          py::dict monitor;
          monitor["name"] = std::string(info.monitor.name);
          monitor["symbol"] = std::string(info.monitor.symbol);
          monitor["unit"] = std::string(info.monitor.unit);
          monitor["threshold"] = info.monitor.threshold;
          monitor["description"] = std::string(info.monitor.description);
          d["monitor"] = monitor;
          py::list failures;
          for (const auto& f : info.failures) {
            py::dict fd;
            fd["name"] = std::string(f.name());
            fd["physical"] = f.physical();
            fd["description"] = std::string(f.description());
            failures.append(fd);
          }
          d["failures"] = failures;
          py::dict design;
          for (const auto& v : info.design_variables) {
            design[py::str(std::string(v.name))] = py::make_tuple(v.lower, v.upper);
          }
          d["design_variables"] = design;
          d["origin"] = info.origin;
          out.append(d);
        }
        return out;
      },
      "The models of the registry: one dict each (name, description, section, section_names, "
      "parameters, monitor {name, symbol, unit, threshold, description}, failures [{name, "
      "physical, description}], design_variables {name: (lower, upper)}, origin: 'built-in' "
      "or the plugin's path).");

  m.def(
      "load_plugin", [](const std::string& path) { return LoadPlugin(path); }, py::arg("path"),
      "Loads a model plugin (a shared library built with GAITCONT_PLUGIN, docs/plugins.md) and "
      "returns the names of the models it added (none when it was loaded before); raises "
      "ValueError naming the file when it cannot be loaded.");
}

}  // namespace gaitcont::python
