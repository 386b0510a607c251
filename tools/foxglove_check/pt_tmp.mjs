import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
const fh = await open(process.argv[2], "r");
const readable = { size: async () => BigInt((await fh.stat()).size), read: async (o, l) => { const b = Buffer.alloc(Number(l)); await fh.read(b, 0, Number(l), Number(o)); return b; } };
const r = await McapIndexedReader.Initialize({ readable, decompressHandlers: await loadDecompressHandlers() });
const odom = new Set(), plan = new Set();
for await (const m of r.readMessages({topics: ["/gpmppi/odom", "/gpmppi/plan"]})) { const t = r.channelsById.get(m.channelId).topic; (t === "/gpmppi/odom" ? odom : plan).add(m.publishTime); }
const missing = [...odom].filter((t) => !plan.has(t)).map((t) => Number(t) / 1e9);
console.log("odom", odom.size, "plan", plan.size, "ticks without a plan:", missing.join(" "));
