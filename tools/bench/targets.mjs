// The quality targets every benchmark judges a fit by (the fit issue's): 0 flipped faces, 0
// crossing pairs, coverage >= 99.5 %, p95 <= 0.3 % and max <= 2 % of the target's diagonal.
// A projection onto a primitive (a sphere, a cylinder) is judged by its faces alone: a coarse
// template's chords cannot lie within 0.3 % of the surface, whatever the fit does.

export const target = { coverage: 0.995, p95Percent: 0.3, maxPercent: 2 };

/// The targets `q` (a report's "quality") misses, by name; empty when it meets them all.
export function misses(q, { onPrimitive = false } = {}) {
  const out = [];
  if (q.flipped_faces > 0) out.push("flipped");
  if (q.self_intersecting_pairs > 0) out.push("crossing");
  if (onPrimitive) {
    if (q.degenerate_faces > 0) out.push("degenerate");
    return out;
  }
  if (q.coverage < target.coverage) out.push("coverage");
  if (q.output_to_target.p95_percent > target.p95Percent) out.push("p95");
  if (q.output_to_target.max_percent > target.maxPercent) out.push("max");
  return out;
}

/// True when the report's target is a primitive (its input names no file).
export function ontoPrimitive(report) {
  const t = report.inputs && report.inputs.target;
  return Boolean(t && (t.primitive || t.kind === "primitive"));
}
