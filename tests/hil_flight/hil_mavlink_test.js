#!/usr/bin/env node
// hil.flight.mavlink: node-mavlink (tests/sim/mavlink/gcs.js) as the ground station of the ARM
// flight binary under QEMU, through `dronecourse-hil --mavlink` (the board's UART2 bridged to
// UDP), the board left on the ground (--no-start): decodes its HEARTBEAT and a stream, sets a
// parameter and reads it back (and has an out-of-range value refused: the unchanged value back
// and the reason as STATUSTEXT), arms and takes off, each command acknowledged ACCEPTED, and
// sees the vehicle armed and climbing. Exit 77 (skipped) when the board image is not built.
//   hil_mavlink_test.js DRONECOURSE_HIL ELF
'use strict';
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const { GroundStation, runSitl, check, checkParamSetReadRefuse, common } = require('../sim/mavlink/gcs');

const MAV_RESULT_ACCEPTED = 0;
const MAV_TYPE_QUADROTOR = 2;
const MAV_MODE_FLAG_SAFETY_ARMED = 128;

function skipOrFail(reason) {
  // The suite's policy (a skip here, a failure under CI=true): tests/skip_or_fail.sh decides.
  try {
    execFileSync(path.join(__dirname, '../skip_or_fail.sh'), [reason], { stdio: 'inherit' });
    process.exit(0);
  } catch (e) {
    process.exit(e.status);
  }
}

async function main() {
  const [hil, elf] = process.argv.slice(2);
  if (!fs.existsSync(elf)) skipOrFail(`${elf} not built (cmake --preset mps2-an386 && cmake --build build/mps2-an386)`);
  const gcs = new GroundStation();
  const port = await gcs.listen();
  // The same executable as the SITL's tests run, with the HIL's own options in front.
  const run = runSitl(hil, ['--firmware', elf, '--mission', 'hover', '--no-start', '--time-limit', '120',
                            '--mavlink', `udp:127.0.0.1:${port}`]);
  try {
    // The board boots, is set to lockstep and restarts before the flight: the bounds below are
    // hang guards, not timings.
    const hb = await gcs.wait('HEARTBEAT', () => true, 90000);
    check(hb.sysid === 1 && hb.compid === 1 && hb.data.type === MAV_TYPE_QUADROTOR,
          `HEARTBEAT from the board: system ${hb.sysid}, component ${hb.compid}, MAV_TYPE ${hb.data.type}`);
    check((hb.data.baseMode & MAV_MODE_FLAG_SAFETY_ARMED) === 0, 'disarmed on the ground');
    const att = await gcs.wait('ATTITUDE', () => true, 30000);
    check(Number.isFinite(att.data.roll) && Math.abs(att.data.roll) < 0.2 && Math.abs(att.data.pitch) < 0.2,
          `ATTITUDE stream: roll ${att.data.roll.toFixed(3)}, pitch ${att.data.pitch.toFixed(3)} rad (level)`);
    await gcs.wait('SYS_STATUS', () => true, 30000);
    check(true, 'SYS_STATUS stream');

    // A parameter set, read back, and a refused one.
    await checkParamSetReadRefuse(gcs, 'FS_RTL_ALT', 20, 500, '[2, 100]', 30000);

    // Commands, and the vehicle acting on them.
    let ack = await gcs.commandAck(400, [1], 30000);  // MAV_CMD_COMPONENT_ARM_DISARM
    check(ack.result === MAV_RESULT_ACCEPTED, 'arm accepted');
    let since = gcs.mark();
    await gcs.wait('HEARTBEAT', (d) => (d.baseMode & MAV_MODE_FLAG_SAFETY_ARMED) !== 0, 30000, since);
    check(true, 'HEARTBEAT says armed');
    ack = await gcs.commandAck(22, [0, 0, 0, 0, 0, 0, 2], 30000);  // MAV_CMD_NAV_TAKEOFF to 2 m
    check(ack.result === MAV_RESULT_ACCEPTED, 'take-off to 2 m accepted');
    since = gcs.mark();
    const up = await gcs.wait('LOCAL_POSITION_NED', (d) => d.z < -1.5, 60000, since);
    check(true, `climbed: LOCAL_POSITION_NED z ${up.data.z.toFixed(2)} m`);
    const glob = await gcs.wait('GLOBAL_POSITION_INT', (d) => d.relativeAlt > 1500, 30000, since);
    check(true, `GLOBAL_POSITION_INT relative altitude ${glob.data.relativeAlt} mm`);

    // Stopped (SIGTERM), the HIL still prints its bridge's counters and the board's `mavlink`.
    run.child.kill('SIGTERM');
    const { out } = await run.done;
    await new Promise((resolve) => setTimeout(resolve, 200));  // datagrams still queued for this socket
    const bridge = /mavlink bridge: (\d+) frames to the ground station.*dropped: (\d+) bad checksum, (\d+) cut short/.exec(out);
    check(bridge !== null, `the HIL's bridge counters: ${bridge && bridge[0]}`);
    check(Number(bridge[1]) === gcs.received.length,
          `every frame the bridge sent decoded by node-mavlink (${gcs.received.length} of ${bridge[1]})`);
    check(bridge[2] === '0' && bridge[3] === '0', 'nothing from the board damaged or cut short');
    const rx = /rx bytes \d+ frames (\d+)[\s\S]*dropped: bad_crc (\d+)[\s\S]*commands (\d+) refused (\d+)/.exec(out);
    check(rx !== null, 'the board\'s `mavlink` console command answered');
    // Sent by this ground station: 3 PARAM_SET/REQUEST_READ, 2 COMMAND_LONG.
    check(rx[1] === '5' && rx[2] === '0', `the board parsed the 5 frames node-mavlink sent (${rx[1]}, bad CRC ${rx[2]})`);
    check(rx[3] === '2' && rx[4] === '0', `and counted 2 commands, none refused (${rx[3]}, ${rx[4]})`);
    // The simulator's truth, not the board's estimate: the referee saw the take-off.
    check(/takeoff\s+ok/.test(out), 'the referee (the simulated truth) saw the vehicle take off');
  } finally {
    run.child.kill('SIGTERM');
    gcs.close();
  }
}

main().catch((e) => { console.error(e.message); process.exit(1); });
