#!/usr/bin/env node
// sitl.mavlink.signing: with MAV_SIGN_EN=1 and the key SHA-256("dronecourse") in MAV_SIGN_K*,
// node-mavlink's unsigned arm command is refused (no acknowledgement, still disarmed), its signed
// one accepted, and a recorded signed frame sent again later (an old timestamp) refused.
//   sitl_signing_test.js DRONECOURSE_SITL
'use strict';
const { GroundStation, runSitl, check, m } = require('./gcs');
const { MavLinkPacketSignature, MavLinkProtocolV2 } = m;

function sleep(ms) { return new Promise((r) => setTimeout(r, ms)); }

async function main() {
  const sitl = process.argv[2];
  const key = MavLinkPacketSignature.key('dronecourse');
  const sets = [];
  for (let k = 0; k < 16; ++k) sets.push('--set', `MAV_SIGN_K${k}=${key.readUInt16LE(2 * k)}`);
  const gcs = new GroundStation();
  const port = await gcs.listen();
  const run = runSitl(sitl, ['--mission', 'hover', '--no-start', '--speed', '5', '--time-limit', '300',
                             '--set', 'MAV_SIGN_EN=1', ...sets, '--mavlink', `udp:127.0.0.1:${port}`]);
  const signed = (msg, when) => {
    const protocol = new MavLinkProtocolV2(gcs.sysid, gcs.compid, MavLinkProtocolV2.IFLAG_SIGNED);
    return protocol.sign(protocol.serialize(msg, gcs.seq++ & 0xff), 1, key, when);
  };
  const armed = async () => (await gcs.wait('HEARTBEAT', () => true, 10000, gcs.mark())).data.baseMode & 128;
  try {
    await gcs.wait('HEARTBEAT', () => true, 20000);
    let since = gcs.mark();
    await gcs.send(gcs.command(400, [1]));
    await sleep(1500);
    check(!gcs.received.slice(since).some((e) => e.name === 'COMMAND_ACK'), 'unsigned arm: no acknowledgement');
    check(!(await armed()), 'unsigned arm: still disarmed');

    const t0 = Date.now();
    const armFrame = signed(gcs.command(400, [1]), t0);
    since = gcs.mark();
    await gcs.sendRaw(armFrame);
    let ack = await gcs.wait('COMMAND_ACK', (d) => d.command === 400, 10000, since);
    check(ack.data.result === 0, 'signed arm accepted');
    check(await armed(), 'armed');

    since = gcs.mark();
    await gcs.sendRaw(signed(gcs.command(400, [0]), t0 + 1000));
    ack = await gcs.wait('COMMAND_ACK', (d) => d.command === 400, 10000, since);
    check(ack.data.result === 0, 'signed disarm (a newer timestamp) accepted');
    await sleep(500);
    check(!(await armed()), 'disarmed');

    since = gcs.mark();
    await gcs.sendRaw(armFrame);  // the arm recorded earlier, sent again
    await sleep(1500);
    check(!gcs.received.slice(since).some((e) => e.name === 'COMMAND_ACK'), 'replayed signed arm: no acknowledgement');
    check(!(await armed()), 'replayed signed arm: still disarmed');

    const forged = signed(gcs.command(400, [1]), t0 + 2000);
    forged[forged.length - 1] ^= 0x55;
    since = gcs.mark();
    await gcs.sendRaw(forged);
    await sleep(1500);
    check(!gcs.received.slice(since).some((e) => e.name === 'COMMAND_ACK'), 'badly signed arm: no acknowledgement');
  } finally {
    run.child.kill('SIGTERM');
    gcs.close();
  }
}

main().catch((e) => { console.error(e.message); process.exit(1); });
