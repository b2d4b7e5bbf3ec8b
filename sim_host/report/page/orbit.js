// A small orbit control for the 3D view (three's addon is an ES module, this page has none):
// drag to turn around the target, shift-drag or right-drag to pan, the wheel to zoom. It
// renders on demand, so an idle page costs nothing.
DC.orbit = function (camera, element, target, render) {
  let radius = camera.position.distanceTo(target);
  const offset = camera.position.clone().sub(target);
  let azimuth = Math.atan2(offset.x, offset.z);
  let elevation = Math.asin(Math.min(1, Math.max(-1, offset.y / radius)));
  let drag = null;

  function place() {
    elevation = Math.min(1.55, Math.max(0.02, elevation));
    camera.position.set(
      target.x + radius * Math.cos(elevation) * Math.sin(azimuth),
      target.y + radius * Math.sin(elevation),
      target.z + radius * Math.cos(elevation) * Math.cos(azimuth));
    camera.lookAt(target);
    render();
  }

  element.addEventListener("contextmenu", (e) => e.preventDefault());
  element.addEventListener("pointerdown", (e) => {
    drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey || e.button === 2 };
    element.setPointerCapture(e.pointerId);
  });
  element.addEventListener("pointerup", () => { drag = null; });
  element.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (drag.pan) {
      // Move the target in the camera's own plane, as far as the pointer moved at its depth.
      const scale = (2 * radius * Math.tan((camera.fov * Math.PI) / 360)) / element.clientHeight;
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 0);
      const up = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 1);
      target.addScaledVector(right, -dx * scale).addScaledVector(up, dy * scale);
    } else {
      azimuth -= dx * 0.008;
      elevation += dy * 0.008;
    }
    place();
  });
  element.addEventListener("wheel", (e) => {
    e.preventDefault();
    radius = Math.min(5000, Math.max(2, radius * Math.exp(e.deltaY * 0.001)));
    place();
  }, { passive: false });
  place();
};
