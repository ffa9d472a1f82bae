#include "ReportSection.h"

#include "core/Json.h"

namespace td::report {
namespace {

void writeKnee(JsonWriter& j, const Knee& k) {
  j.key("rule").beginObject().field("kind", k.kind);
  if (k.kind == "absolute") j.field("bound", k.bound);
  else j.field("tolerance", k.tolerance).field("floor", k.floor);
  if (!k.limits.empty()) {
    j.key("limits").beginObject();
    for (const auto& [metric, bound] : k.limits) j.field(metric, bound);
    j.endObject();
  }
  j.endObject();
}

void writePoint(JsonWriter& j, const Point& p) {
  j.beginObject().field("label", p.label).key("params").beginObject();
  for (const auto& [k, v] : p.params) j.field(k, v);
  for (const auto& [k, v] : p.textParams) j.field(k, v);
  j.endObject().key("error").beginObject();
  for (const auto& [k, v] : p.error) j.field(k, v);
  j.endObject().field("ms", p.ms).endObject();
}

void writeCurve(JsonWriter& j, const Curve& c) {
  j.beginObject().field("title", c.title).field("x_label", c.xLabel).field("y_label", c.yLabel);
  j.field("log_x", c.logX).field("log_y", c.logY).key("series").beginArray();
  for (const Curve::Series& s : c.series) {
    j.beginObject().field("name", s.name).key("x").beginArray();
    for (double x : s.x) j.value(x);
    j.endArray().key("y").beginArray();
    for (double y : s.y) j.value(y);
    j.endArray().endObject();
  }
  j.endArray().endObject();
}

}  // namespace

std::string sectionToJson(const Section& s, const RunSettings& run) {
  JsonWriter j;
  j.beginObject().field("section", s.name).field("title", s.title).field("question", s.question);
  j.field("api", platform::apiName(run.api)).field("quick", run.quick);
  j.field("width", run.width).field("height", run.height).field("runs", run.runs);
  j.field("frames", run.frames);
  j.field("workload", s.workload).field("cost", s.cost);
  j.field("metric", s.metric).field("metric_text", s.metricText);
  writeKnee(j, s.knee);
  j.field("default", s.defaultLabel).field("default_reason", s.defaultReason);
  j.field("skipped", s.skipped);
  j.key("points").beginArray();
  for (const Point& p : s.points) writePoint(j, p);
  j.endArray().key("curves").beginArray();
  for (const Curve& c : s.curves) writeCurve(j, c);
  j.endArray().key("checks").beginArray();
  for (const Check& c : s.checks)
    j.beginObject().field("param", c.param).field("metric", c.metric).field("slack", c.slack).endObject();
  j.endArray().key("notes").beginArray();
  for (const std::string& n : s.notes) j.value(n);
  j.endArray().endObject();
  return j.str() + "\n";
}

}  // namespace td::report
