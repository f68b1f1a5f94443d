// The extension module gaitcont._gaitcont; the package gaitcont (python/gaitcont/) re-exports it.
#include "bindings.h"
#include "gaitcont/version.h"

PYBIND11_MODULE(_gaitcont, m) {
  namespace gp = gaitcont::python;
  m.doc() =
      "gaitcont: limit cycles, stability and continuation of walking robots with impacts "
      "(C++ core, pybind11 bindings). See docs/python.md.";
  m.attr("__version__") = GAITCONT_VERSION;
  gp::BindParams(m);
  gp::BindSimulate(m);
  gp::BindGait(m);
  gp::BindBranch(m);
  gp::BindOptimize(m);
  gp::BindCurve(m);
  gp::BindAnalysis(m);
}
