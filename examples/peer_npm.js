// peer_npm.js - times the npm package fast-2d-poisson-disk-sampling (the peer of
// ss_bridson_u32) on the unit square at a radius: node peer_npm.js RADIUS [TRIES]
// Prints one line, "count seconds": the points of the last fill and the least CPU time of
// two fills. Run by the benchmark (make bench) side by side with the library's Bridson.
const FPDS = require('fast-2d-poisson-disk-sampling');
const radius = parseFloat(process.argv[2]);
const tries = process.argv.length > 3 ? parseInt(process.argv[3], 10) : 30;
if (!(radius > 0 && radius < 0.5) || !(tries > 0)) {
  process.stderr.write('usage: node peer_npm.js RADIUS [TRIES]\n');
  process.exit(2);
}
let best = Infinity, count = 0;
for (let rep = 0; rep < 2; ++rep) {
  const c0 = process.cpuUsage();
  const pts = new FPDS({shape: [1, 1], radius: radius, tries: tries}).fill();
  const c = process.cpuUsage(c0);
  best = Math.min(best, (c.user + c.system) / 1e6);
  count = pts.length;
}
console.log(count + ' ' + best);
