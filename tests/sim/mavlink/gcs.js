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

module.exports = { GroundStation, runSitl, check, m, common, minimal };
