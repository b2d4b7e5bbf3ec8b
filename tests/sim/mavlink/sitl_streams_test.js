#!/usr/bin/env node
// sitl.mavlink.streams: a hover at 10x real time with --mavlink (faster loses datagrams in the
// receiving socket); node-mavlink decodes every
// stream the vehicle sends (heartbeat, status, attitude, positions, sonar, gimbal, log lines) and
// the values agree with the flight (a quadrotor, armed while it flies, up where it hovers).
//   sitl_streams_test.js DRONECOURSE_SITL
'use strict';
const { GroundStation, runSitl, check } = require('./gcs');

async function main() {
  const sitl = process.argv[2];
  const gcs = new GroundStation();
  const port = await gcs.listen();
  const run = runSitl(sitl, ['--mission', 'hover', '--seed', '2', '--speed', '10', '--mavlink', `udp:127.0.0.1:${port}`]);
  const { code, out } = await run.done;
  await new Promise((r) => setTimeout(r, 300));  // the last datagrams
  gcs.close();
  check(code === 0, `hover flown (exit ${code})${code === 0 ? '' : '\n' + out}`);
  const by = (name) => gcs.received.filter((e) => e.name === name);
  const hb = by('HEARTBEAT');
  check(hb.length >= 10, `${hb.length} heartbeats (1 Hz over the hover)`);
  check(hb.every((e) => e.data.type === 2 && e.sysid === 1 && e.compid === 1), 'heartbeats of a quadrotor, system 1 component 1');
  check(hb.some((e) => (e.data.baseMode & 128) !== 0) && (hb[0].data.baseMode & 128) === 0, 'disarmed at first, armed later');
  const seqs = gcs.received.map((e) => e.seq);
  check(seqs.every((s, k) => k === 0 || s === ((seqs[k - 1] + 1) & 0xff)), `sequence numbers consecutive over ${seqs.length} frames`);
  const st = by('SYS_STATUS');
  check(st.length >= 10 && st.some((e) => (e.data.onboardControlSensorsHealth & 0x200000) !== 0), 'SYS_STATUS with a healthy AHRS');
  const att = by('ATTITUDE');
  check(att.length >= 100, `${att.length} ATTITUDE at 10 Hz`);
  check(att.every((e) => Math.abs(e.data.roll) < 0.5 && Math.abs(e.data.pitch) < 0.5), 'level attitude');
  const lp = by('LOCAL_POSITION_NED');
  const minZ = Math.min(...lp.map((e) => e.data.z));
  check(lp.length >= 100 && minZ < -1.0, `LOCAL_POSITION_NED climbs (lowest z ${minZ.toFixed(2)} m)`);
  const gp = by('GLOBAL_POSITION_INT');
  const last = gp[gp.length - 1].data;
  check(Math.abs(last.lat / 1e7 - 46.5191) < 0.001 && Math.abs(last.lon / 1e7 - 6.5668) < 0.001, `GLOBAL_POSITION_INT near home (${last.lat / 1e7}, ${last.lon / 1e7})`);
  const lastLp = lp[lp.length - 1].data;
  check(Math.abs(last.relativeAlt / 1000 + lastLp.z) < 0.05, `relative altitude ${last.relativeAlt} mm is -z`);
  const ds = by('DISTANCE_SENSOR');
  check(ds.length >= 50 && ds.some((e) => e.data.currentDistance <= e.data.maxDistance && e.data.currentDistance > 50), `${ds.length} DISTANCE_SENSOR with readings`);
  const gs = by('GIMBAL_DEVICE_ATTITUDE_STATUS');
  check(gs.length >= 50, `${gs.length} GIMBAL_DEVICE_ATTITUDE_STATUS`);
  const q = gs[gs.length - 1].data.q;
  check(Math.abs(Math.hypot(...q) - 1) < 1e-3, 'gimbal quaternion of unit norm');
  const tx = by('STATUSTEXT');
  check(tx.some((e) => /takeoff/.test(e.data.text)), `log lines as STATUSTEXT (${tx.length}, e.g. "${tx.length ? tx[0].data.text : ''}")`);
}

main().catch((e) => { console.error(e.message); process.exit(1); });
