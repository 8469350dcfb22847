// Writes the derived targets of the real-targets benchmark into a folder, from CGAL's bunny00:
//   bunny-points.ply            its vertices, as a point cloud without normals
//   bunny-points-noise.ply      the same with Gaussian noise of 0.2 % of the diagonal
//   bunny-points-outliers.ply   the same plus 5 % outliers spread over the bounding box
//   bunny-half.off              bunny00 with the faces on one side of a plane removed (a one-sided scan)
//   bunny-sub2.ply              bunny00 subdivided twice (each triangle into four), binary
//   bunny-1m-points.ply         1,000,000 points spread over bunny00 by area, binary
// Usage: node tools/bench/make-target-cases.mjs BUNNY00.off OUTDIR. Deterministic (a fixed seed).
import { readFileSync, writeFileSync, mkdirSync } from "node:fs";

const [input, outdir] = process.argv.slice(2);
mkdirSync(outdir, { recursive: true });

// OFF: header, counts, vertices, faces (comments after '#').
const tokens = readFileSync(input, "utf8").split("\n").map((l) => l.split("#")[0]).join(" ").split(/\s+/).filter(Boolean);
let at = tokens[0] === "OFF" ? 1 : 0;
const nv = +tokens[at++], nf = +tokens[at++];
at++;
const P = new Float64Array(nv * 3);
for (let i = 0; i < nv * 3; ++i) P[i] = +tokens[at++];
const F = [];
for (let f = 0; f < nf; ++f) {
  const n = +tokens[at++];
  const corners = [];
  for (let k = 0; k < n; ++k) corners.push(+tokens[at++]);
  for (let k = 1; k + 1 < n; ++k) F.push([corners[0], corners[k], corners[k + 1]]);
}

// A small deterministic generator (mulberry32) and Gaussian samples (Box-Muller).
let state = 12345;
const random = () => {
  state = (state + 0x6d2b79f5) | 0;
  let t = Math.imul(state ^ (state >>> 15), 1 | state);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const gaussian = () => Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());

const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
for (let i = 0; i < nv; ++i)
  for (let k = 0; k < 3; ++k) (lo[k] = Math.min(lo[k], P[3 * i + k])), (hi[k] = Math.max(hi[k], P[3 * i + k]));
const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);

function writeAsciiCloud(name, points) {
  const lines = [`ply`, `format ascii 1.0`, `element vertex ${points.length / 3}`, `property float x`, `property float y`,
    `property float z`, `end_header`];
  for (let i = 0; i < points.length; i += 3) lines.push(`${points[i]} ${points[i + 1]} ${points[i + 2]}`);
  writeFileSync(`${outdir}/${name}`, lines.join("\n") + "\n");
}

function writeBinaryPly(name, points, triangles) {
  const count = points.length / 3;
  let header = `ply\nformat binary_little_endian 1.0\nelement vertex ${count}\nproperty float x\nproperty float y\nproperty float z\n`;
  if (triangles) header += `element face ${triangles.length / 3}\nproperty list uchar int vertex_indices\n`;
  header += "end_header\n";
  const head = Buffer.from(header, "ascii");
  const body = Buffer.alloc(count * 12 + (triangles ? (triangles.length / 3) * 13 : 0));
  let o = 0;
  for (let i = 0; i < points.length; ++i, o += 4) body.writeFloatLE(points[i], o);
  if (triangles)
    for (let t = 0; t < triangles.length; t += 3) {
      body.writeUInt8(3, o++);
      for (let k = 0; k < 3; ++k, o += 4) body.writeInt32LE(triangles[t + k], o);
    }
  writeFileSync(`${outdir}/${name}`, Buffer.concat([head, body]));
}

writeAsciiCloud("bunny-points.ply", P);
const noisy = Float64Array.from(P, (x) => x + 0.002 * diagonal * gaussian());
writeAsciiCloud("bunny-points-noise.ply", noisy);
const outliers = Math.round(0.05 * nv);
const withOutliers = new Float64Array((nv + outliers) * 3);
withOutliers.set(P);
for (let i = nv * 3; i < withOutliers.length; ++i) withOutliers[i] = lo[i % 3] + random() * (hi[i % 3] - lo[i % 3]);
writeAsciiCloud("bunny-points-outliers.ply", withOutliers);

// One side of a plane through the centre, across the bunny's longest extent.
const axis = [0, 1, 2].reduce((a, k) => (hi[k] - lo[k] > hi[a] - lo[a] ? k : a), 0);
const middle = 0.5 * (lo[axis] + hi[axis]);
const kept = F.filter((t) => (P[3 * t[0] + axis] + P[3 * t[1] + axis] + P[3 * t[2] + axis]) / 3 < middle);
const offLines = ["OFF", `${nv} ${kept.length} 0`];
for (let i = 0; i < nv; ++i) offLines.push(`${P[3 * i]} ${P[3 * i + 1]} ${P[3 * i + 2]}`);
for (const t of kept) offLines.push(`3 ${t[0]} ${t[1]} ${t[2]}`);
writeFileSync(`${outdir}/bunny-half.off`, offLines.join("\n") + "\n");

// Two rounds of 1-to-4 subdivision at edge midpoints (the surface keeps its shape exactly).
let points = Array.from(P), triangles = F.map((t) => t.slice());
for (let round = 0; round < 2; ++round) {
  const midpoint = new Map();
  const middleOf = (a, b) => {
    const key = a < b ? a * 4194304 + b : b * 4194304 + a;
    let m = midpoint.get(key);
    if (m === undefined) {
      m = points.length / 3;
      for (let k = 0; k < 3; ++k) points.push(0.5 * (points[3 * a + k] + points[3 * b + k]));
      midpoint.set(key, m);
    }
    return m;
  };
  const next = [];
  for (const [a, b, c] of triangles) {
    const ab = middleOf(a, b), bc = middleOf(b, c), ca = middleOf(c, a);
    next.push([a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]);
  }
  triangles = next;
}
writeBinaryPly("bunny-sub2.ply", Float32Array.from(points), Int32Array.from(triangles.flat()));

// 1,000,000 points, faces drawn by area, points uniform inside them.
const area = F.map(([a, b, c]) => {
  const u = [0, 1, 2].map((k) => P[3 * b + k] - P[3 * a + k]), v = [0, 1, 2].map((k) => P[3 * c + k] - P[3 * a + k]);
  return 0.5 * Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
});
const cumulative = new Float64Array(area.length);
area.reduce((sum, x, i) => (cumulative[i] = sum + x), 0);
const total = cumulative[cumulative.length - 1];
const million = new Float32Array(3000000);
for (let i = 0; i < 1000000; ++i) {
  const x = random() * total;
  let lo2 = 0, hi2 = cumulative.length - 1;
  while (lo2 < hi2) {
    const mid = (lo2 + hi2) >> 1;
    if (cumulative[mid] < x) lo2 = mid + 1;
    else hi2 = mid;
  }
  const [a, b, c] = F[lo2];
  const r1 = Math.sqrt(random()), r2 = random();
  const wa = 1 - r1, wb = r1 * (1 - r2), wc = r1 * r2;
  for (let k = 0; k < 3; ++k) million[3 * i + k] = wa * P[3 * a + k] + wb * P[3 * b + k] + wc * P[3 * c + k];
}
writeBinaryPly("bunny-1m-points.ply", million, null);
console.error(`make-target-cases: wrote 6 targets to ${outdir} (bunny00 diagonal ${diagonal.toFixed(4)})`);
