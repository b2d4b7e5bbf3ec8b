// Reads a dronecourse ULog with @foxglove/ulog (a reader written by others) and checks it against
// what the run said independently of the logger:
//   node ulog_check.js FILE.ulg COUNTS PARAMS [CSV] [--expect-param NAME=VALUE]... [--expect-log TEXT]...
//     [--expect-info KEY=VALUE]...
// COUNTS: the SITL's stderr ("ulog: topic NAME N", from each topic's own publication counter);
// PARAMS: `dronecourse-sitl --params` (every firmware parameter and its default);
// CSV: the --log of the same run: its IMU, fix and magnetometer columns must be found, equal to
// the last bit, in the ULog's messages of the same timestamps. ULOG_CHECK_REL_TOL=X allows a
// relative difference of X instead. ULOG_CHECK_IMU_BY_ORDER=1 matches the IMU samples by order
// instead of by timestamp: the k-th sensor_imu message must hold the k-th IMU sample of the CSV,
// stamped no later than the CSV says (the HIL: the board stamps an IMU sample with its arrival
// over CAN, drivers/nav/cyphal_nav.cpp, which is the previous step's time in lockstep).
"use strict";
const fs = require("fs");
const path = require("path");

function fail(message) {
  console.error("FAIL: " + message);
  process.exit(1);
}

async function main() {
  const args = process.argv.slice(2);
  const positional = [];
  const expectParams = [];
  const expectLogs = [];
  const expectInfo = [];
  for (let i = 0; i < args.length; i++) {
    if (args[i] === "--expect-param") expectParams.push(args[++i]);
    else if (args[i] === "--expect-log") expectLogs.push(args[++i]);
    else if (args[i] === "--expect-info") expectInfo.push(args[++i]);
    else positional.push(args[i]);
  }
  const [ulogPath, countsPath, paramsPath, csvPath] = positional;
  if (!ulogPath || !countsPath) fail("usage: ulog_check.js FILE.ulg COUNTS [PARAMS] [CSV] [--expect-...]");

  // Resolved from the repository's node_modules (the test runs from the build tree).
  const root = path.resolve(__dirname, "..", "..");
  const { ULog, MessageType } = require(path.join(root, "node_modules", "@foxglove", "ulog"));
  const { FileReader } = require(path.join(root, "node_modules", "@foxglove", "ulog", "node"));

  const ulog = new ULog(new FileReader(ulogPath));
  await ulog.open();
  const header = ulog.header;
  if (header.version !== 1) fail(`ULog version ${header.version}, expected 1`);

  // Information messages.
  for (const kv of expectInfo) {
    const [key, value] = kv.split("=");
    const got = header.information.get(key);
    if (got === undefined) fail(`information '${key}' missing (have ${[...header.information.keys()].join(", ")})`);
    if (String(got) !== value) fail(`information ${key} = '${got}', expected '${value}'`);
  }

  // Every topic subscribed, with one data message per publication.
  const counts = new Map();
  for (const line of fs.readFileSync(countsPath, "utf8").split("\n")) {
    const m = /^ulog: topic (\S+) (\d+)$/.exec(line);
    if (m) counts.set(m[1], Number(m[2]));
  }
  if (counts.size === 0) fail(`no 'ulog: topic' lines in ${countsPath}`);
  const byName = new Map();
  for (const [msgId, sub] of ulog.subscriptions) byName.set(sub.name, msgId);
  const dataCounts = ulog.dataMessageCounts();
  for (const [topic, n] of counts) {
    if (!byName.has(topic)) fail(`topic ${topic} not subscribed in the ULog`);
    const got = dataCounts.get(byName.get(topic)) ?? 0;
    if (got !== n) fail(`topic ${topic}: ${got} data messages, ${n} publications`);
    const def = header.definitions.get(topic);
    if (!def || def.fields[0].name !== "timestamp") fail(`topic ${topic}: format without a leading timestamp`);
  }
  if (byName.size !== counts.size) fail(`${byName.size} subscriptions, ${counts.size} topics`);

  // Parameters at start: every firmware parameter, at its default unless the run set it.
  const expected = new Map();
  if (paramsPath) {
    for (const line of fs.readFileSync(paramsPath, "utf8").split("\n")) {
      const m = /^[ *] +(\S+)\s+= (\S+)/.exec(line);  // "*": not at its default
      if (m && !m[1].startsWith("SIM_")) expected.set(m[1], Number(m[2]));
    }
    if (expected.size === 0) fail(`no parameters in ${paramsPath}`);
  }
  const initialSet = new Map();
  for (const kv of expectParams) {
    const [name, value] = kv.split("=");
    initialSet.set(name, Number(value));
  }
  for (const [name, value] of initialSet) expected.set(name, value);
  for (const [name, value] of expected) {
    const p = header.parameters.get(name);
    if (!p) fail(`parameter ${name} missing from the ULog`);
    // --params prints %g: six significant digits.
    const tolerance = Math.abs(value) * 1e-5 + 1e-9;
    if (Math.abs(p.value - value) > tolerance) fail(`parameter ${name} = ${p.value}, expected ${value}`);
  }
  if (paramsPath && header.parameters.size !== expected.size) {
    fail(`${header.parameters.size} parameters in the ULog, ${expected.size} in --params`);
  }

  // Data section: logged strings and parameter changes; messages by timestamp for the CSV check.
  const logs = [];
  const changes = [];
  const byTimestamp = new Map();  // "topic timestamp" -> value
  const wanted = new Set(["sensor_imu", "sensor_position_fix", "sensor_mag"].map((t) => byName.get(t)));
  const imuInOrder = [];
  for await (const msg of ulog.readMessages()) {
    if (msg.type === MessageType.Log) logs.push(msg);
    else if (msg.type === MessageType.Parameter) changes.push(msg);
    else if (msg.type === MessageType.Data && wanted.has(msg.msgId)) {
      byTimestamp.set(`${ulog.subscriptions.get(msg.msgId).name} ${msg.value.timestamp}`, msg.value);
      if (msg.msgId === byName.get("sensor_imu")) imuInOrder.push(msg.value);
    }
  }
  for (const text of expectLogs) {
    if (!logs.some((l) => l.message.includes(text))) {
      fail(`no logged string with '${text}' (${logs.length} strings: ${logs.slice(0, 5).map((l) => l.message).join(" | ")})`);
    }
  }
  for (const l of logs) {
    if (l.logLevel < 0x30 || l.logLevel > 0x37) fail(`log level ${l.logLevel} is not '0'..'7'`);
  }

  let checked = 0;
  const relTol = Number(process.env.ULOG_CHECK_REL_TOL || 0);
  const imuByOrder = process.env.ULOG_CHECK_IMU_BY_ORDER === "1";
  let imuNext = 0, imuLast = null;
  if (csvPath) {
    const lines = fs.readFileSync(csvPath, "utf8").trim().split("\n");
    const cols = lines[0].split(",");
    const col = (name) => {
      const k = cols.indexOf(name);
      if (k < 0) fail(`CSV has no column ${name}`);
      return k;
    };
    const groups = [
      ["sensor_imu", "imu_t_us", [["gyro_rad_s", ["gyro_x", "gyro_y", "gyro_z"]], ["accel_m_s2", ["acc_x", "acc_y", "acc_z"]]]],
      ["sensor_position_fix", "fix_t_us", [["position_m", ["fix_x", "fix_y", "fix_z"]], ["velocity_m_s", ["fix_vx", "fix_vy", "fix_vz"]]]],
      ["sensor_mag", "mag_t_us", [["field_gauss", ["mag_x", "mag_y", "mag_z"]]]],
    ];
    for (let r = 1; r < lines.length; r++) {
      const row = lines[r].split(",");
      for (const [topic, tcol, fields] of groups) {
        const t = row[col(tcol)];
        let m;
        if (imuByOrder && topic === "sensor_imu") {
          if (t === "") continue;
          if (t !== imuLast) {  // a row repeats the last sample until a new one comes
            if (imuNext >= imuInOrder.length) fail(`CSV row ${r}: IMU sample ${imuNext + 1}, the ULog has ${imuInOrder.length}`);
            m = imuInOrder[imuNext++];
            if (m.timestamp > BigInt(t)) fail(`CSV row ${r}: sensor_imu stamped ${m.timestamp} us, after the sample's ${t} us`);
            imuLast = t;
          } else {
            m = imuInOrder[imuNext - 1];
          }
        } else {
          if (t === "" || t === "0") continue;
          m = byTimestamp.get(`${topic} ${t}`);
        }
        if (!m) fail(`CSV row ${r}: no ${topic} message at ${t} us in the ULog`);
        for (const [field, names] of fields) {
          names.forEach((name, k) => {
            const want = Math.fround(Number(row[col(name)]));
            const off = Math.abs(m[field][k] - want);
            if (relTol === 0 ? m[field][k] !== want : !(off <= relTol * Math.abs(want))) {
              fail(`CSV row ${r}: ${topic}.${field}[${k}] = ${m[field][k]}, CSV ${want}`);
            }
          });
        }
        checked++;
      }
    }
    if (checked < lines.length) fail(`only ${checked} CSV samples checked over ${lines.length - 1} rows`);
    if (imuByOrder && imuNext !== imuInOrder.length) fail(`${imuInOrder.length} sensor_imu messages, ${imuNext} IMU samples in the CSV`);
  }
  console.log(`ok: ${counts.size} topics, ${[...dataCounts.values()].reduce((a, b) => a + b, 0)} data messages, ` +
              `${header.parameters.size} parameters, ${changes.length} parameter changes, ${logs.length} strings, ` +
              `${checked} CSV samples equal`);
  if (process.env.ULOG_CHECK_CHANGES) {
    const want = Number(process.env.ULOG_CHECK_CHANGES);
    if (changes.length !== want) fail(`${changes.length} parameter changes, expected ${want}`);
  }
}

main().catch((e) => fail(e.stack || String(e)));
