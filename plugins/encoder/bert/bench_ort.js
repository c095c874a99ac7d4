// Times an ONNX model of bench_ort.py in ONNX Runtime (onnxruntime-node): one intra-op and one
// inter-op thread, every graph optimisation, sequential execution. Texts sorted by length, each
// batch padded to its longest and masked. Prints {"version", "seconds", "cpu_seconds"}, each
// {batch: seconds}.
//   node bench_ort.js MODEL.onnx IDS.json BATCH...
const ort = require("onnxruntime-node");
const fs = require("fs");

async function main() {
  const [model, idsFile, ...batches] = process.argv.slice(2);
  const texts = JSON.parse(fs.readFileSync(idsFile)).sort((a, b) => a.length - b.length);
  const session = await ort.InferenceSession.create(model, {
    intraOpNumThreads: 1, interOpNumThreads: 1, graphOptimizationLevel: "all",
    executionMode: "sequential"});
  const run = async (batch) => {
    const n = Math.max(...batch.map((t) => t.length));
    const ids = new BigInt64Array(batch.length * n);
    const pad = new Uint8Array(batch.length * n).fill(1);
    batch.forEach((t, i) => t.forEach((id, j) => { ids[i * n + j] = BigInt(id); pad[i * n + j] = 0; }));
    await session.run({ids: new ort.Tensor("int64", ids, [batch.length, n]),
                       pad: new ort.Tensor("bool", pad, [batch.length, n])});
  };
  await run(texts.slice(0, 2));  // warm up
  // Wall seconds, and CPU seconds of the process (one intra-op thread: the figure a loaded
  // machine does not inflate).
  const seconds = {}, cpuSeconds = {};
  for (const b of batches.map(Number)) {
    const start = process.hrtime.bigint(), cpu = process.cpuUsage();
    for (let first = 0; first < texts.length; first += b) await run(texts.slice(first, first + b));
    seconds[b] = Number(process.hrtime.bigint() - start) / 1e9;
    const used = process.cpuUsage(cpu);
    cpuSeconds[b] = (used.user + used.system) / 1e6;
  }
  const version = require("onnxruntime-node/package.json").version;
  console.log(JSON.stringify({version, seconds, cpu_seconds: cpuSeconds}));
}

main().catch((e) => { console.error(String(e)); process.exit(1); });
