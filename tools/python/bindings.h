#pragma once
// The parts of the `millimap` Python module, one per file, each adding its classes to `module`
// (module.cpp puts them together).

#include <pybind11/pybind11.h>

namespace millimap::python {

void BindRecording(pybind11::module_& module);  // millimap.Recording
void BindSimulator(pybind11::module_& module);  // millimap.Scene, millimap.RadarSimulator
void BindDataset(pybind11::module_& module);    // millimap.Dataset

}  // namespace millimap::python
