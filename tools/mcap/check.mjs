// Reads an MCAP file with the MCAP project's own TypeScript reader (@mcap/core, pinned by
// package-lock.json) twice: indexed, as a viewer seeks (header, summary, chunk indexes, messages
// by topic and from a time on, chunk CRCs checked), and as a stream from start to end (every
// record, the data section's CRC checked). Prints what it found as one JSON object; exits 1
// with the reader's message if either fails.
//   node tools/mcap/check.mjs FILE.mcap [SEEK_NS]
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { open, readFile } from "node:fs/promises";

const [file, seekText] = process.argv.slice(2);
const handle = await open(file, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, length) => {
    const buffer = new Uint8Array(Number(length));
    await handle.read(buffer, 0, buffer.length, Number(offset));
    return buffer;
  },
};

try {
  const reader = await McapIndexedReader.Initialize({ readable });
  const topics = new Map([...reader.channelsById].map(([id, c]) => [id, c.topic]));
  const perTopic = {};
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const topic = topics.get(message.channelId);
    const entry = (perTopic[topic] ??= { count: 0, first: null, last: null });
    entry.count += 1;
    entry.first ??= message.logTime.toString();
    entry.last = message.logTime.toString();
    JSON.parse(new TextDecoder().decode(message.data)); // every message is JSON
  }
  let fromSeek = 0;
  if (seekText !== undefined) {
    for await (const message of reader.readMessages({ startTime: BigInt(seekText) })) {
      if (message.logTime < BigInt(seekText)) throw new Error("a seek returned an earlier message");
      fromSeek += 1;
    }
  }

  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(await readFile(file));
  const records = {};
  for (let record; (record = stream.nextRecord()); ) records[record.type] = (records[record.type] ?? 0) + 1;
  if (!stream.done()) throw new Error("the stream reader did not reach the end");

  console.log(JSON.stringify({
    header: { profile: reader.header.profile, library: reader.header.library },
    schemas: [...reader.schemasById.values()].map((s) => ({ id: s.id, name: s.name, encoding: s.encoding })),
    channels: [...reader.channelsById.values()].map((c) => ({
      id: c.id, topic: c.topic, schema: reader.schemasById.get(c.schemaId)?.name,
      messageEncoding: c.messageEncoding, metadata: Object.fromEntries(c.metadata),
    })),
    statistics: {
      messageCount: reader.statistics.messageCount.toString(),
      start: reader.statistics.messageStartTime.toString(),
      end: reader.statistics.messageEndTime.toString(),
      chunkCount: reader.statistics.chunkCount,
    },
    chunkIndexes: reader.chunkIndexes.length,
    topics: perTopic,
    fromSeek,
    streamRecords: records,
  }));
} catch (error) {
  console.error(`${file}: ${error.message}`);
  process.exit(1);
} finally {
  await handle.close();
}
