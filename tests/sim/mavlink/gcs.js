// A minimal ground station on node-mavlink (an implementation nobody here wrote): a UDP socket
// the vehicle sends to, every packet decoded by node-mavlink's own parser, and helpers to send
// and to wait for what comes back. Shared by the SITL and HIL MAVLink tests.
'use strict';
const dgram = require('dgram');
const path = require('path');
const { spawn } = require('child_process');
const root = path.resolve(__dirname, '../../..');
const m = require(path.join(root, 'node_modules/node-mavlink'));
const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } = m;

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };

class GroundStation {
  constructor() {
    this.socket = dgram.createSocket('udp4');
    this.splitter = new MavLinkPacketSplitter();
    this.parser = this.splitter.pipe(new MavLinkPacketParser());
    this.received = [];  // {name, sysid, compid, seq, data}
    this.waiters = [];
    this.peer = null;
    this.seq = 0;
    this.sysid = 255;
    this.compid = 190;
    this.parser.on('data', (packet) => this.onPacket(packet));
    this.socket.on('message', (buf, rinfo) => {
      this.peer = rinfo;  // answer where the vehicle sends from
      this.splitter.write(buf);
    });
  }

  listen() {
    return new Promise((resolve) => this.socket.bind(0, '127.0.0.1', () => resolve(this.socket.address().port)));
  }

  onPacket(packet) {
    const clazz = REGISTRY[packet.header.msgid];
    if (!clazz) return;
    const data = packet.protocol.data(packet.payload, clazz);
    const entry = { name: clazz.MSG_NAME, sysid: packet.header.sysid, compid: packet.header.compid,
                    seq: packet.header.seq, data, packet };
    this.received.push(entry);
    this.waiters = this.waiters.filter((w) => {
      if (w.name === entry.name && w.pred(entry.data, entry)) { clearTimeout(w.timer); w.resolve(entry); return false; }
      return true;
    });
  }

  // The first message named name (already received after `since`, or to come) that pred accepts.
  wait(name, pred = () => true, timeoutMs = 20000, since = 0) {
    const have = this.received.slice(since).find((e) => e.name === name && pred(e.data, e));
    if (have) return Promise.resolve(have);
    return new Promise((resolve, reject) => {
      const w = { name, pred, resolve };
      w.timer = setTimeout(() => {
        this.waiters = this.waiters.filter((x) => x !== w);
        reject(new Error(`timed out after ${timeoutMs} ms waiting for ${name}`));
      }, timeoutMs);
      this.waiters.push(w);
    });
  }

  mark() { return this.received.length; }

  serialize(msg) {
    const protocol = new MavLinkProtocolV2(this.sysid, this.compid);
    return protocol.serialize(msg, this.seq++ & 0xff);
  }

  sendRaw(buf) {
    if (!this.peer) throw new Error('no vehicle heard yet');
    return new Promise((resolve, reject) => this.socket.send(buf, this.peer.port, this.peer.address, (e) => (e ? reject(e) : resolve())));
  }

  send(msg) { return this.sendRaw(this.serialize(msg)); }

  command(command, params = [], target = [1, 1]) {
    const c = new common.CommandLong();
    c.targetSystem = target[0];
    c.targetComponent = target[1];
    c.command = command;
    c.confirmation = 0;
    for (let k = 0; k < 7; ++k) c[`_param${k + 1}`] = params[k] || 0;
    return c;
  }

  // Sends a COMMAND_LONG and waits for its COMMAND_ACK.
  async commandAck(command, params = [], timeoutMs = 20000) {
    const since = this.mark();
    await this.send(this.command(command, params));
    return (await this.wait('COMMAND_ACK', (d) => d.command === command, timeoutMs, since)).data;
  }

  close() { this.socket.close(); }
}

// Runs dronecourse-sitl with args; resolves with its exit code and output when it ends.
function runSitl(sitl, args) {
  const child = spawn(sitl, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  child.stdout.on('data', (d) => { out += d; });
  child.stderr.on('data', (d) => { out += d; });
  const done = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal, out })));
  return { child, done, output: () => out };
}

function check(condition, what) {
  if (!condition) throw new Error(`FAILED: ${what}`);
  console.log(`ok: ${what}`);
}

// The parameter protocol on one parameter, as every client test asks it: PARAM_SET to a value
// in range answered by PARAM_VALUE with it, PARAM_REQUEST_READ reading it back, and PARAM_SET to
// a value out of range answered with the unchanged value and a STATUSTEXT giving the range.
async function checkParamSetReadRefuse(gcs, id, good, bad, range, timeoutMs) {
  const set = (value) => {
    const s = new common.ParamSet();
    s.targetSystem = 1;
    s.targetComponent = 1;
    s.paramId = id;
    s.paramValue = value;
    s.paramType = 9;  // MAV_PARAM_TYPE_REAL32
    return s;
  };
  const valueOf = (d) => d.paramId === id;
  let since = gcs.mark();
  await gcs.send(set(good));
  let v = await gcs.wait('PARAM_VALUE', valueOf, timeoutMs, since);
  check(v.data.paramValue === good, `PARAM_SET ${id} ${good} answered with ${good}`);
  since = gcs.mark();
  const read = new common.ParamRequestRead();
  read.targetSystem = 1;
  read.targetComponent = 1;
  read.paramId = id;
  read.paramIndex = -1;
  await gcs.send(read);
  v = await gcs.wait('PARAM_VALUE', valueOf, timeoutMs, since);
  check(v.data.paramValue === good, `PARAM_REQUEST_READ ${id}: ${good}`);
  since = gcs.mark();
  await gcs.send(set(bad));
  v = await gcs.wait('PARAM_VALUE', valueOf, timeoutMs, since);
  const why = await gcs.wait('STATUSTEXT', (d) => new RegExp(`${id}.*refused`).test(d.text), timeoutMs, since);
  check(v.data.paramValue === good, `PARAM_SET ${id} ${bad} refused: answered with the unchanged ${good}`);
  check(why.data.text.includes(range), `and why: "${why.data.text}"`);
}

module.exports = { GroundStation, runSitl, check, checkParamSetReadRefuse, m, common, minimal };
