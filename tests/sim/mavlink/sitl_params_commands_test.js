#!/usr/bin/env node
// sitl.mavlink.params_commands: node-mavlink as the ground station of a SITL vehicle left to it
// (--no-start): downloads the whole parameter list, sets one parameter and has an out-of-range
// value refused (the unchanged value back, the reason as STATUSTEXT), then arms, takes off, flies
// a phase of the mission by its user command and lands, each command acknowledged; an unknown
// command is acknowledged UNSUPPORTED.
//   sitl_params_commands_test.js DRONECOURSE_SITL
'use strict';
const { GroundStation, runSitl, check, checkParamSetReadRefuse, common } = require('./gcs');

const MAV_RESULT_ACCEPTED = 0;
const MAV_RESULT_UNSUPPORTED = 3;

async function main() {
  const sitl = process.argv[2];
  const gcs = new GroundStation();
  const port = await gcs.listen();
  const run = runSitl(sitl, ['--mission', 'hover', '--no-start', '--speed', '5', '--time-limit', '300',
                             '--mavlink', `udp:127.0.0.1:${port}`]);
  try {
    await gcs.wait('HEARTBEAT', () => true, 20000);
    check(true, 'vehicle heard');

    // The whole parameter list.
    let since = gcs.mark();
    const list = new common.ParamRequestList();
    list.targetSystem = 1;
    list.targetComponent = 1;
    await gcs.send(list);
    const first = await gcs.wait('PARAM_VALUE', () => true, 10000, since);
    const count = first.data.paramCount;
    await gcs.wait('PARAM_VALUE', (d) => d.paramIndex === count - 1, 20000, since);
    const values = gcs.received.slice(since).filter((e) => e.name === 'PARAM_VALUE');
    const indexes = new Set(values.map((e) => e.data.paramIndex));
    check(count > 100 && indexes.size === count, `parameter list: ${indexes.size} of ${count}`);
    const rtl = values.find((e) => e.data.paramId === 'FS_RTL_ALT');
    check(rtl && rtl.data.paramValue === 15 && rtl.data.paramType === 9, 'FS_RTL_ALT listed as REAL32 15');
    const sysid = values.find((e) => e.data.paramId === 'MAV_SYS_ID');
    check(sysid && sysid.data.paramValue === 1 && sysid.data.paramType === 6, 'MAV_SYS_ID listed as INT32 1');

    // Set one, and one refused.
    await checkParamSetReadRefuse(gcs, 'FS_RTL_ALT', 20, 500, '[2, 100]', 10000);

    // Commands.
    let ack = await gcs.commandAck(512, [33]);  // MAV_CMD_REQUEST_MESSAGE: not implemented
    check(ack.result === MAV_RESULT_UNSUPPORTED, `unknown command acknowledged UNSUPPORTED (${ack.result})`);
    ack = await gcs.commandAck(400, [1]);
    check(ack.result === MAV_RESULT_ACCEPTED, 'arm accepted');
    since = gcs.mark();
    await gcs.wait('HEARTBEAT', (d) => (d.baseMode & 128) !== 0, 10000, since);
    check(true, 'heartbeat says armed');
    ack = await gcs.commandAck(22, [0, 0, 0, 0, 0, 0, 4]);
    check(ack.result === MAV_RESULT_ACCEPTED, 'take-off to 4 m accepted');
    since = gcs.mark();
    await gcs.wait('LOCAL_POSITION_NED', (d) => d.z < -3.5, 30000, since);
    check(true, 'climbed above 3.5 m');
    ack = await gcs.commandAck(31013, [0, 0, 0, 0, 5, 0, -4]);  // MAV_CMD_USER_4: go to N 5, E 0, D -4
    check(ack.result === MAV_RESULT_ACCEPTED, 'go-to (user command 4) accepted');
    since = gcs.mark();
    await gcs.wait('LOCAL_POSITION_NED', (d) => d.x > 4.0 && d.z < -3.0, 30000, since);
    check(true, 'flew 4 m north');
    ack = await gcs.commandAck(21);
    check(ack.result === MAV_RESULT_ACCEPTED, 'land accepted');
    since = gcs.mark();
    await gcs.wait('LOCAL_POSITION_NED', (d) => d.z > -0.3, 60000, since);
    check(true, 'landed');
  } finally {
    run.child.kill('SIGTERM');
    gcs.close();
  }
}

main().catch((e) => { console.error(e.message); process.exit(1); });
