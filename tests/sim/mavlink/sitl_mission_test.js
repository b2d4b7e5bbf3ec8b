#!/usr/bin/env node
// sitl.mavlink.mission: node-mavlink uploads a two-waypoint mission (MISSION_COUNT, the items
// the vehicle asks for with MISSION_REQUEST_INT, its MISSION_ACK), downloads it back, has a
// five-waypoint one refused (NO_SPACE, the old mission kept), and starts the waypoint phase
// (MAV_CMD_USER_1); the vehicle flies it and the simulator's referee judges 2/2.
//   sitl_mission_test.js DRONECOURSE_SITL
'use strict';
const { GroundStation, runSitl, check, common } = require('./gcs');

const WAYPOINTS = [[12, 4, -6], [12, -8, -8]];  // north, east, down (m)

async function upload(gcs, items) {
  const since = gcs.mark();
  const count = new common.MissionCount();
  count.targetSystem = 1;
  count.targetComponent = 1;
  count.count = items.length;
  count.missionType = 0;
  await gcs.send(count);
  for (;;) {
    const next = await Promise.race([
      gcs.wait('MISSION_REQUEST_INT', () => true, 10000, gcs.mark()),
      gcs.wait('MISSION_ACK', () => true, 10000, since),
    ]);
    if (next.name === 'MISSION_ACK') return next.data.type;
    const k = next.data.seq;
    const it = new common.MissionItemInt();
    it.targetSystem = 1;
    it.targetComponent = 1;
    it.seq = k;
    it.frame = 1;  // MAV_FRAME_LOCAL_NED
    it.command = 16;  // MAV_CMD_NAV_WAYPOINT
    it.current = k === 0 ? 1 : 0;
    it.autocontinue = 1;
    it.param1 = 0; it.param2 = 2; it.param3 = 0; it.param4 = 0;
    it.x = Math.round(items[k][0] * 1e4);
    it.y = Math.round(items[k][1] * 1e4);
    it.z = items[k][2];
    it.missionType = 0;
    await gcs.send(it);
  }
}

async function main() {
  const sitl = process.argv[2];
  const gcs = new GroundStation();
  const port = await gcs.listen();
  const run = runSitl(sitl, ['--mission', 'waypoints', '--no-start', '--speed', '10', '--time-limit', '150', '--json',
                             '--mavlink', `udp:127.0.0.1:${port}`]);
  try {
    await gcs.wait('HEARTBEAT', () => true, 20000);
    let result = await upload(gcs, [[1, 1, -5], [2, 2, -5], [3, 3, -5], [4, 4, -5], [5, 5, -5]]);
    check(result === 4, `five waypoints refused NO_SPACE (${result})`);
    result = await upload(gcs, WAYPOINTS);
    check(result === 0, `two waypoints accepted (${result})`);

    // Download it back.
    let since = gcs.mark();
    const list = new common.MissionRequestList();
    list.targetSystem = 1;
    list.targetComponent = 1;
    list.missionType = 0;
    await gcs.send(list);
    const count = await gcs.wait('MISSION_COUNT', () => true, 10000, since);
    check(count.data.count === 2, `download: MISSION_COUNT ${count.data.count}`);
    for (let k = 0; k < 2; ++k) {
      since = gcs.mark();
      const rq = new common.MissionRequestInt();
      rq.targetSystem = 1;
      rq.targetComponent = 1;
      rq.seq = k;
      rq.missionType = 0;
      await gcs.send(rq);
      const it = (await gcs.wait('MISSION_ITEM_INT', (d) => d.seq === k, 10000, since)).data;
      check(it.x === WAYPOINTS[k][0] * 1e4 && it.y === WAYPOINTS[k][1] * 1e4 && it.z === WAYPOINTS[k][2] && it.command === 16,
            `download: item ${k} (${it.x / 1e4}, ${it.y / 1e4}, ${it.z})`);
    }
    const done = new common.MissionAck();
    done.targetSystem = 1;
    done.targetComponent = 1;
    done.type = 0;
    done.missionType = 0;
    await gcs.send(done);

    const ack = await gcs.commandAck(31010);  // MAV_CMD_USER_1: the waypoint phase
    check(ack.result === 0, 'waypoint phase (user command 1) accepted');
    const { code, out } = await run.done;
    const summary = JSON.parse(out.trim().split('\n').filter((l) => l.startsWith('{')).pop());
    const phase = summary.phases.find((p) => p.name === 'waypoints');
    check(code === 0 && summary.success, `mission judged a success (exit ${code}, ${summary.failure_reason})`);
    check(summary.waypoint_times_s.length === 2 && phase && phase.success,
          `referee: ${summary.waypoint_times_s.length} waypoints passed at ${summary.waypoint_times_s.join(', ')} s (${phase && phase.detail})`);
  } finally {
    run.child.kill('SIGTERM');
    gcs.close();
  }
}

main().catch((e) => { console.error(e.message); process.exit(1); });
