// Reads an MCAP recording of gpmppi the way Foxglove does and prints what it decodes, one JSON
// object per message, then a summary line with the count per topic and each topic's schema name.
// The stack's own types come with omgidl schemas, their ROS 2 views with ros2msg ones (the ros2
// profile, as rosbag2 writes them). Exits 1 on any error (a CRC mismatch, a schema that
// does not parse, a message that does not decode).
//
//   node check_recording.mjs FILE [--max-array N]   (arrays are cut to N elements, default 3)
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { parse as parseRosMsg } from "@foxglove/rosmsg";
import { MessageReader as Ros2MessageReader } from "@foxglove/rosmsg2-serialization";

const args = process.argv.slice(2);
if (args.length < 1 || args[0] === "--help") {
  console.error("usage: node check_recording.mjs FILE [--max-array N]");
  process.exit(2);
}
const file = args[0];
const at = args.indexOf("--max-array");
const maxArray = at >= 0 ? Number(args[at + 1]) : 3;

// JSON cannot hold bigint or typed arrays: strings and short plain arrays instead.
function plain(value) {
  if (typeof value === "bigint") return value.toString();
  if (ArrayBuffer.isView(value)) return Array.from(value.slice(0, maxArray), plain);
  if (Array.isArray(value)) return value.slice(0, maxArray).map(plain);
  if (value && typeof value === "object") {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = plain(v);
    return out;
  }
  return value;
}

const handle = await open(file, "r");
try {
  const size = (await handle.stat()).size;
  const readable = {
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      const { bytesRead } = await handle.read(buffer, 0, Number(length), Number(offset));
      if (bytesRead !== Number(length)) throw new Error(`short read at offset ${offset}`);
      return buffer;
    },
  };
  const reader = await McapIndexedReader.Initialize({
    readable,
    decompressHandlers: await loadDecompressHandlers(),
  });
  const decoders = new Map();  // by channel id
  const schemas = {};  // schema name by topic
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema || channel.messageEncoding !== "cdr") {
      throw new Error(`channel ${channel.topic}: no schema, or not cdr`);
    }
    const text = new TextDecoder().decode(schema.data);
    if (schema.encoding === "omgidl") {
      decoders.set(id, new MessageReader(schema.name, parseIDL(text)));
    } else if (schema.encoding === "ros2msg") {
      decoders.set(id, new Ros2MessageReader(parseRosMsg(text, { ros2: true })));
    } else {
      throw new Error(`channel ${channel.topic}: schema encoding ${schema.encoding}`);
    }
    schemas[channel.topic] = schema.name;
  }
  const counts = {};
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(m.channelId);
    const message = decoders.get(m.channelId).readMessage(m.data);
    counts[channel.topic] = (counts[channel.topic] ?? 0) + 1;
    console.log(JSON.stringify({
      topic: channel.topic,
      log_time: m.logTime.toString(),
      publish_time: m.publishTime.toString(),
      message: plain(message),
    }));
  }
  const expected = reader.statistics ? Number(reader.statistics.messageCount) : undefined;
  const total = Object.values(counts).reduce((a, b) => a + b, 0);
  if (expected !== undefined && expected !== total) {
    throw new Error(`statistics say ${expected} messages, read ${total}`);
  }
  console.log(JSON.stringify({ summary: counts, schemas }));
} catch (e) {
  console.error(`check_recording: ${e.message ?? e}`);
  process.exitCode = 1;
} finally {
  await handle.close();
}
