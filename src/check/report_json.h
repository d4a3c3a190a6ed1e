// The JSON text of a CheckReport, shared by `tetfront check --json` and the
// Python binding: "file", "valid", a key per defect class (count, title,
// first offenders) in the report's order, then "figures".
#pragma once
#include <string>

#include "tetfront/check.h"

namespace tetfront::check {

std::string report_json(const std::string& input, const CheckReport& report);

}  // namespace tetfront::check
