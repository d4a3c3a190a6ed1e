#include "check/report_json.h"

#include "io/json_writer.h"

namespace tetfront::check {

std::string report_json(const std::string& input, const CheckReport& report) {
  io::JsonObject root;
  root.add("file", input).add("valid", report.valid());
  for (const DefectClass& c : report.defects) {
    io::JsonArray first;
    for (const Offender& o : c.first) {
      io::JsonArray indices;
      for (const long long i : o.indices) indices.push(i);
      first.push(io::JsonObject().add("indices", indices).add("text", o.text));
    }
    root.add(c.key, io::JsonObject().add("count", c.count).add("title", c.title).add("first", first));
  }
  io::JsonObject figures;
  for (const Figure& f : report.figures) figures.add(f.key, f.text);
  root.add("figures", figures);
  return root.str() + "\n";
}

}  // namespace tetfront::check
