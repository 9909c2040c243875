/* ErosReplay: the 3D replay of one eros walk, in the browser (docs/viewer.md).

     const viewer = ErosReplay.create(containerElement, data, options);
     viewer.load(otherData);   // swap in another walk (the dashboard does this)

   `data` is the compact form scripts/viewerlib.py makes from an `eros eval --trace` file
   (replay_data): the header's links, link_shapes, sole_sensors and terrain, the result, and
   per frame t, link_poses (flat, 7 numbers a link: x y z qx qy qz qw, world, z up), the
   eight sole forces, torso pitch, roll and x. Needs THREE (libjs-three r111) and
   THREE.OrbitControls, loaded before this file.

   options: autoplay (default true), loop (default true), follow (default true),
   speed (default 1), offset (the camera's first place from the torso, m; default
   [0.8, -1.15, 0.22]: in front, to the robot's right, a little above), keyboard (an element or document: the space bar plays and pauses
   while it or something in it has the focus; default: the container), title (text for
   the top-left corner; default data.title).

   The viewer object is also the test hook (window.erosReplay on the replay page): ready
   (true once the first frame of a walk is drawn), frames, frame, playing, errors,
   seek(i) (shows frame i, rendered before it returns), seekFall() (the frame where a fall
   begins, from the result's fall.onset_s), play(), pause(). */
(function (global) {
  'use strict';

  const SPEEDS = [0.25, 0.5, 1, 2, 4];
  const CONTACT_MIN_N = 0.5;     // a sole sensor with more force than this shows a marker
  const CONTACT_FULL_N = 20;     // the force at which a marker is at its largest and reddest
  const END_HOLD_S = 1.0;        // looping: how long the last frame stays before the walk restarts
  const MAX_ERRORS = 50;

  function el(tag, className, parent, text) {
    const e = document.createElement(tag);
    if (className) e.className = className;
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }

  function fmt(x, digits) {
    return (typeof x === 'number' && isFinite(x)) ? x.toFixed(digits) : '—';
  }

  function lowerBound(ts, t) {  // the last index i with ts[i] <= t (0 if none)
    let lo = 0, hi = ts.length - 1;
    if (!(t >= ts[0])) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // Link colours: torso and head light, the left side blue, the right side orange, feet
  // darker, joint spheres dark grey.
  function linkColour(name, kind) {
    if (kind === 'sphere') return 0x4a5058;
    const left = /left/.test(name), right = /right/.test(name);
    if (/foot/.test(name)) return left ? 0x234a7a : right ? 0x8a431c : 0x555555;
    if (/arm|elbow|shoulder/.test(name)) return left ? 0x6f9fdc : right ? 0xeea070 : 0x999999;
    if (left) return 0x3f7fd0;
    if (right) return 0xe07b39;
    return 0xdfe3e8;
  }

  function checkData(data) {
    if (!data || typeof data !== 'object') return 'no replay data';
    if (data.format !== 'eros-replay') return 'not eros replay data (format ' + data.format + ')';
    const f = data.frames;
    if (!Array.isArray(data.links) || !Array.isArray(data.link_shapes) || data.link_shapes.length !== data.links.length)
      return 'the replay data has no link shapes for its links';
    if (!f || !Array.isArray(f.t) || f.t.length === 0) return 'the replay data has no frames';
    const n = f.t.length, width = 7 * data.links.length;
    for (const key of ['poses', 'sole', 'pitch', 'roll', 'x']) {
      if (!Array.isArray(f[key]) || f[key].length !== n) return 'the replay data\'s frames.' + key + ' does not have ' + n + ' entries';
    }
    for (let i = 0; i < n; i++) {
      if (!Array.isArray(f.poses[i]) || f.poses[i].length !== width) return 'frame ' + i + ' does not have a pose for every link';
    }
    return null;
  }

  class Viewer {
    constructor(container, data, options) {
      this.container = container;
      this.options = options || {};
      this.ready = false;
      this.frames = 0;
      this.frame = 0;
      this.playing = false;
      this.errors = [];
      this.speed = SPEEDS.indexOf(this.options.speed) >= 0 ? this.options.speed : 1;
      this.follow = this.options.follow !== false;
      this.loop = this.options.loop !== false;
      this.data = null;
      this._time = 0;
      this._hold = 0;
      this._dirty = true;
      this._last = null;
      this._disposed = false;
      this._walk = [];          // what load() adds to the scene, removed by the next load()

      container.classList.add('er-root');
      this.view = el('div', 'er-view', container);
      this.titleBox = el('div', 'er-title', container);
      this.readout = el('div', 'er-readout', container);
      this.messageBox = el('div', 'er-message', container);
      this.bar = el('div', 'er-bar', container);
      this._buildBar();
      this._readoutCells();
      this._message('loading…');

      try {
        this._initGL();
      } catch (e) {
        this._fail('No 3D view: WebGL is not available in this browser (' + (e && e.message || e) +
          '). Try another browser, or enable hardware acceleration / WebGL in its settings.');
        if (data && !checkData(data)) {  // the walk's title and result still show
          this.titleBox.textContent = this.options.title || data.title || '';
          this._cells.fitness.textContent = this._fitnessText(data.result);
        }
        return;
      }
      this._loop = this._loop.bind(this);
      if (data) this.load(data);
      else { this._message('no walk loaded yet'); this._render(); }
      this._raf = requestAnimationFrame(this._loop);
    }

    // --- set-up -------------------------------------------------------------------------------

    _initGL() {
      if (typeof THREE === 'undefined') throw new Error('three.js did not load');
      if (typeof THREE.OrbitControls !== 'function') throw new Error('OrbitControls.js did not load');
      const canvas = document.createElement('canvas');
      canvas.className = 'er-canvas';
      canvas.tabIndex = 0;
      const attributes = { alpha: false, antialias: true, preserveDrawingBuffer: true, depth: true };
      const gl = canvas.getContext('webgl', attributes) || canvas.getContext('experimental-webgl', attributes);
      if (!gl) throw new Error('the browser gave no WebGL context');
      const renderer = new THREE.WebGLRenderer({ canvas: canvas, context: gl, antialias: true, preserveDrawingBuffer: true });
      renderer.setPixelRatio(Math.min(global.devicePixelRatio || 1, 2));
      renderer.shadowMap.enabled = true;
      renderer.shadowMap.type = THREE.PCFSoftShadowMap;
      this.renderer = renderer;
      this.view.appendChild(canvas);
      canvas.addEventListener('webglcontextlost', (event) => {
        event.preventDefault();
        this._fail('The 3D view lost its WebGL context (too many 3D views open at once?). Reload the page.');
      });

      const scene = new THREE.Scene();
      scene.background = new THREE.Color(0xdde5ee);
      scene.fog = new THREE.Fog(0xdde5ee, 6, 16);
      this.scene = scene;

      const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 60);
      camera.up.set(0, 0, 1);   // z is up in eros' world: set before the controls read it
      camera.position.set(0.8, -1.15, 0.47);
      this.camera = camera;
      const controls = new THREE.OrbitControls(camera, canvas);
      controls.target.set(0, 0, 0.25);
      controls.minDistance = 0.15;
      controls.maxDistance = 15;
      controls.maxPolarAngle = Math.PI * 0.52;
      controls.addEventListener('change', () => { this._dirty = true; });
      controls.update();
      this.controls = controls;

      const hemisphere = new THREE.HemisphereLight(0xffffff, 0x7d725f, 0.5);
      hemisphere.position.set(0, 0, 1);
      scene.add(hemisphere);
      scene.add(new THREE.AmbientLight(0xffffff, 0.12));
      const sun = new THREE.DirectionalLight(0xffffff, 0.75);
      sun.castShadow = true;
      sun.shadow.mapSize.set(1024, 1024);
      const s = sun.shadow.camera;
      s.left = -0.8; s.right = 0.8; s.top = 0.8; s.bottom = -0.8; s.near = 0.1; s.far = 8;
      sun.shadow.bias = -0.0005;
      scene.add(sun);
      scene.add(sun.target);
      this.sun = sun;
      this._sunOffset = new THREE.Vector3(1.2, -1.6, 3.0);
      this._placeSun(new THREE.Vector3(0, 0, 0.25));

      this._resize();
      if (typeof ResizeObserver === 'function') {
        this._resizeObserver = new ResizeObserver(() => this._resize());
        this._resizeObserver.observe(this.container);
      } else {
        this._onWindowResize = () => this._resize();
        global.addEventListener('resize', this._onWindowResize);
      }
    }

    _buildBar() {
      const bar = this.bar;
      this.playButton = el('button', 'er-play', bar, '▶');
      this.playButton.type = 'button';
      this.playButton.title = 'play / pause (space bar)';
      this.slider = el('input', 'er-slider', bar);
      this.slider.type = 'range';
      this.slider.min = 0; this.slider.max = 0; this.slider.step = 1; this.slider.value = 0;
      this.slider.title = 'scrub';
      this.timeLabel = el('span', 'er-time', bar, '0.00 s');
      this.speedSelect = el('select', 'er-speed', bar);
      this.speedSelect.title = 'playback speed';
      for (const s of SPEEDS) {
        const o = el('option', null, this.speedSelect, s + '×');
        o.value = String(s);
        if (s === this.speed) o.selected = true;
      }
      // Jumps to the moment the fall begins (the result's fall.onset_s), shown for a walk that fell.
      this.fallButton = el('button', 'er-fall', bar, 'fall');
      this.fallButton.type = 'button';
      this.fallButton.hidden = true;
      const follow = el('label', 'er-follow', bar);
      this.followBox = el('input', null, follow);
      this.followBox.type = 'checkbox';
      this.followBox.checked = this.follow;
      el('span', null, follow, 'follow');
      follow.title = 'the camera follows the torso';

      this.playButton.addEventListener('click', () => { this.toggle(); this.playButton.blur(); });
      this.fallButton.addEventListener('click', () => { this.pause(); this.seekFall(); this.fallButton.blur(); });
      this.slider.addEventListener('input', () => { this.pause(); this.seek(Number(this.slider.value)); });
      this.speedSelect.addEventListener('change', () => { this.setSpeed(Number(this.speedSelect.value)); this.speedSelect.blur(); });
      this.followBox.addEventListener('change', () => { this.setFollow(this.followBox.checked); this.followBox.blur(); });

      const keys = this.options.keyboard || this.container;
      if (keys === this.container && this.container.tabIndex < 0) this.container.tabIndex = 0;
      this._keyTarget = keys;
      this._onKey = (event) => {
        if (event.code !== 'Space' && event.key !== ' ') return;
        const t = event.target;
        if (t && (t.tagName === 'TEXTAREA' || (t.tagName === 'INPUT' && t.type === 'text') || t.isContentEditable)) return;
        if (keys !== document && !this.container.contains(t)) return;
        event.preventDefault();
        if (!event.repeat) this.toggle();
      };
      keys.addEventListener('keydown', this._onKey);
    }

    _readoutCells() {
      const rows = [['time', 'time'], ['distance', 'distance'], ['pitch', 'tilt pitch'], ['roll', 'tilt roll'],
        ['soles', 'sole force'], ['fitness', 'fitness']];
      this._cells = {};
      const table = el('table', null, this.readout);
      for (const [key, label] of rows) {
        const tr = el('tr', null, table);
        el('th', null, tr, label);
        this._cells[key] = el('td', null, tr, '—');
      }
    }

    _message(text) {
      this.messageBox.textContent = text || '';
      this.messageBox.style.display = text ? '' : 'none';
    }

    _error(message) {
      const text = String(message);
      if (this.errors.length < MAX_ERRORS && this.errors[this.errors.length - 1] !== text) this.errors.push(text);
      if (global.console) console.error('ErosReplay: ' + text);
    }

    _fail(message) {
      this._error(message);
      this._message(message);
      this.messageBox.classList.add('er-error');
      this.playing = false;
    }

    _resize() {
      if (!this.renderer) return;
      const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
      if (w === this._w && h === this._h) return;
      this._w = w; this._h = h;
      this.renderer.setSize(w, h, false);
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
      this._dirty = true;
    }

    _placeSun(target) {
      this.sun.target.position.copy(target);
      this.sun.position.copy(target).add(this._sunOffset);
      this.sun.target.updateMatrixWorld();
    }

    // --- a walk -------------------------------------------------------------------------------

    /* Replaces the walk shown (robot, ground, frames). Keeps the playing state, the speed, the
       follow setting and the camera's offset from the torso. Returns false (and shows why)
       when the data cannot be shown. */
    load(data) {
      if (this._disposed || !this.renderer) return false;
      try {
        const problem = checkData(data);
        if (problem) { this._fail('Cannot show this walk: ' + problem); return false; }
        this.messageBox.classList.remove('er-error');
        const first = !this._loaded, wasPlaying = this.playing;
        this.pause();
        this._clearWalk();
        this.data = data;
        const f = data.frames;
        this.frames = f.t.length;
        this.frame = 0;
        this._time = f.t[0];
        this._hold = 0;
        this._x0 = f.x[0];
        this._buildRobot(data);
        this._buildGround(data);
        this.slider.max = this.frames - 1;
        this.titleBox.textContent = this.options.title || data.title || '';
        this._cells.fitness.textContent = this._fitnessText(data.result);
        this._cells.fitness.title = this._fitnessTitle(data.result);
        const fall = this._fallOnset(data.result);
        this.fallButton.hidden = fall === null;
        if (fall !== null) {
          const how = data.result.fall;
          this.fallButton.title = 'jump to where the fall begins, ' + fmt(fall, 2) + ' s: ' + how.direction +
            (how.side ? ' to the ' + how.side : '') + ', stance ' + how.stance + ', first sign ' + how.first_sign;
        }

        // The camera: the same offset from the torso as before (or the default 3/4 view).
        const p = f.poses[0];
        const target = new THREE.Vector3(p[0], p[1], this._targetZ(p[2]));
        const offset = this._loaded ? this.camera.position.clone().sub(this.controls.target)
          : new THREE.Vector3().fromArray(this.options.offset || [0.8, -1.15, 0.22]);
        this.controls.target.copy(target);
        this.camera.position.copy(target).add(offset);
        this.controls.update();
        this._loaded = true;
        this._message(null);
        this._show(0);
        this._render();
        this.ready = true;
        if (first ? this.options.autoplay !== false : wasPlaying) this.play();
        return true;
      } catch (e) {
        this._fail('Cannot show this walk: ' + (e && e.message || e));
        return false;
      }
    }

    _targetZ(torsoZ) { return Math.max(0.1, 0.85 * torsoZ); }

    _clearWalk() {
      for (const object of this._walk) {
        this.scene.remove(object);
        object.traverse((o) => {
          if (o.geometry) o.geometry.dispose();
          if (o.material) (Array.isArray(o.material) ? o.material : [o.material]).forEach((m) => m.dispose());
        });
      }
      this._walk = [];
      this.ready = false;
      this.frames = 0;
      this.frame = 0;
    }

    _add(object) {
      this.scene.add(object);
      this._walk.push(object);
      return object;
    }

    _buildRobot(data) {
      const robot = this._add(new THREE.Group());
      robot.name = 'robot';
      this._links = [];
      const materials = {};
      const material = (colour) => materials[colour] || (materials[colour] =
        new THREE.MeshStandardMaterial({ color: colour, roughness: 0.6, metalness: 0.05 }));
      data.link_shapes.forEach((link) => {
        const group = new THREE.Group();
        group.name = link.name;
        for (const shape of link.shapes || []) {
          let geometry;
          if (shape.kind === 'box') geometry = new THREE.BoxBufferGeometry(shape.size_m[0], shape.size_m[1], shape.size_m[2]);
          else if (shape.kind === 'sphere') geometry = new THREE.SphereBufferGeometry(shape.radius_m, 16, 12);
          else { this._error('link ' + link.name + ': unknown shape kind ' + shape.kind + ' (not drawn)'); continue; }
          const mesh = new THREE.Mesh(geometry, material(linkColour(link.name, shape.kind)));
          const c = shape.centre_m || [0, 0, 0];
          mesh.position.set(c[0], c[1], c[2]);
          mesh.castShadow = true;
          mesh.receiveShadow = true;
          group.add(mesh);
        }
        robot.add(group);
        this._links.push(group);
      });

      // The sole sensors' contact markers.
      const markers = this._add(new THREE.Group());
      markers.name = 'contacts';
      this._sensors = [];
      const sphere = new THREE.SphereBufferGeometry(1, 14, 10);
      (data.sole_sensors || []).forEach((sensor, index) => {
        if (!(sensor.link >= 0 && sensor.link < this._links.length)) {
          this._error('sole sensor ' + sensor.name + ': no link ' + sensor.link);
          return;
        }
        const mesh = new THREE.Mesh(sphere, new THREE.MeshBasicMaterial({ color: 0xffcc00, transparent: true, opacity: 0.85 }));
        mesh.visible = false;
        mesh.renderOrder = 2;
        markers.add(mesh);
        this._sensors.push({ index: index, link: sensor.link, left: /^left/.test(sensor.name || ''),
          position: new THREE.Vector3().fromArray(sensor.position_m), mesh: mesh });
      });
      this._tmp = new THREE.Vector3();
      this._tmpQ = new THREE.Quaternion();
      this._cold = new THREE.Color(0xffd000);
      this._hot = new THREE.Color(0xe01010);
    }

    _buildGround(data) {
      const f = data.frames;
      let xmin = Infinity, xmax = -Infinity;
      for (const x of f.x) { if (x < xmin) xmin = x; if (x > xmax) xmax = x; }
      if (data.terrain) this._buildTerrain(data.terrain);
      else this._buildPlane(Math.floor(xmin) - 3, Math.ceil(xmax) + 3);
      if (data.task) this._buildTask(data.task);
    }

    // What the walk was asked for beside what it did: the walked ground track (orange), and
    // the commanded path (blue) or the point to walk to with its arrival circle (blue).
    _buildTask(task) {
      const z = (x, y) => (this._groundHeight ? this._groundHeight(x, y) : 0) + 0.003;
      const line = (points, colour) => {
        const flat = [];
        for (const [x, y] of points) flat.push(x, y, z(x, y));
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(flat), 3));
        return this._add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour })));
      };
      if (task.walked_m.length > 1) line(task.walked_m, 0xd9822b).name = 'walked path';
      if (!task.reference_m.length) return;
      if (task.kind === 'go_to') {
        const [tx, ty] = task.reference_m[task.reference_m.length - 1];
        const r = task.arrive_radius_m || 0.1, ring = [];
        for (let i = 0; i <= 48; i++) ring.push([tx + r * Math.cos(i * Math.PI / 24), ty + r * Math.sin(i * Math.PI / 24)]);
        line(ring, 0x2b6cd9).name = 'target';
        line([[tx - r / 2, ty], [tx + r / 2, ty]], 0x2b6cd9);
        line([[tx, ty - r / 2], [tx, ty + r / 2]], 0x2b6cd9);
      } else {
        line(task.reference_m, 0x2b6cd9).name = 'commanded path';
      }
    }

    _buildPlane(x0, x1) {
      const size = 2 * Math.ceil(Math.max(x1 - x0, 8) / 2);
      const cx = Math.round((x0 + x1) / 2);
      const ground = this._add(new THREE.Mesh(new THREE.PlaneBufferGeometry(size, size),
        new THREE.MeshStandardMaterial({ color: 0x8d9886, roughness: 0.95, metalness: 0,
          polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 })));
      ground.position.set(cx, 0, 0);
      ground.receiveShadow = true;
      ground.name = 'ground';
      // The grid as short segments: a line with an end behind the camera is dropped whole by
      // some WebGL implementations (SwiftShader), so no line is longer than half a metre.
      const gx = cx - size / 2, gy = -size / 2;
      const minor = [], major = [];
      for (let i = 0; i <= size * 10; i++) {
        const list = i % 10 === 0 ? major : minor;
        for (let j = 0; j < size * 2; j++) {
          const a = j * 0.5, b = a + 0.5, k = i * 0.1;
          list.push(gx + k, gy + a, 0, gx + k, gy + b, 0);   // along y
          list.push(gx + a, gy + k, 0, gx + b, gy + k, 0);   // along x
        }
      }
      [[minor, 0x9aa197, 0.0004], [major, 0x505a64, 0.0008]].forEach(([points, colour, z]) => {
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(points), 3));
        this._add(new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colour }))).position.z = z;
      });
      this._groundHeight = () => 0;
    }

    _buildTerrain(terrain) {
      const cols = terrain.columns, rows = terrain.rows, cell = terrain.cell_m;
      const ox = terrain.origin_x_m, oy = terrain.origin_y_m;
      const heights = terrain.heights_m;
      if (!(cols >= 2 && rows >= 2 && heights.length === cols * rows)) {
        this._error('terrain: ' + heights.length + ' heights for ' + cols + ' x ' + rows + '; drawing flat ground instead');
        this._buildPlane(-3, 6);
        return;
      }
      // Colour by the bumps: each height above or below the mean of its 5 x 5 neighbourhood,
      // so they show on a slope too (the light shows the slope).
      const bumps = new Float32Array(cols * rows);
      let span = 1e-6;
      for (let r = 0; r < rows; r++) {
        for (let k = 0; k < cols; k++) {
          let sum = 0, n = 0;
          for (let dr = -2; dr <= 2; dr++) {
            const rr = r + dr;
            if (rr < 0 || rr >= rows) continue;
            for (let dk = -2; dk <= 2; dk++) {
              const kk = k + dk;
              if (kk < 0 || kk >= cols) continue;
              sum += heights[rr * cols + kk]; n++;
            }
          }
          const b = heights[r * cols + k] - sum / n;
          bumps[r * cols + k] = b;
          if (Math.abs(b) > span) span = Math.abs(b);
        }
      }
      const positions = new Float32Array(cols * rows * 3);
      const colours = new Float32Array(cols * rows * 3);
      const low = new THREE.Color(0x7b6a4e), high = new THREE.Color(0xe6dcb8), c = new THREE.Color();
      for (let r = 0; r < rows; r++) {
        for (let k = 0; k < cols; k++) {
          const i = r * cols + k, h = heights[i];
          positions[3 * i] = ox + k * cell;
          positions[3 * i + 1] = oy + r * cell;
          positions[3 * i + 2] = h;
          c.copy(low).lerp(high, 0.5 + 0.5 * bumps[i] / span);
          colours[3 * i] = c.r; colours[3 * i + 1] = c.g; colours[3 * i + 2] = c.b;
        }
      }
      const index = [];
      for (let r = 0; r + 1 < rows; r++) {
        for (let k = 0; k + 1 < cols; k++) {
          // Split along the diagonal from (column + 1, row) to (column, row + 1), as Bullet's
          // heightfield does (docs/terrain.md), so the mesh is the ground the robot walked on.
          const a = r * cols + k, b = a + 1, d = a + cols, e = d + 1;
          index.push(a, b, d, b, e, d);
        }
      }
      const geometry = new THREE.BufferGeometry();
      geometry.setIndex(index);
      geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
      geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
      geometry.computeVertexNormals();
      const mesh = this._add(new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({
        vertexColors: THREE.VertexColors, roughness: 0.9, metalness: 0,
        polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 })));
      mesh.receiveShadow = true;
      mesh.name = 'terrain';

      // Lines every metre, lying on the bumps, for distances.
      const height = (x, y) => {
        const fx = Math.min(Math.max((x - ox) / cell, 0), cols - 1), fy = Math.min(Math.max((y - oy) / cell, 0), rows - 1);
        const k = Math.min(Math.floor(fx), cols - 2), r = Math.min(Math.floor(fy), rows - 2);
        const u = fx - k, v = fy - r;
        const h00 = heights[r * cols + k], h10 = heights[r * cols + k + 1];
        const h01 = heights[(r + 1) * cols + k], h11 = heights[(r + 1) * cols + k + 1];
        return u + v <= 1 ? h00 + u * (h10 - h00) + v * (h01 - h00)    // on the mesh's triangles
          : h11 + (1 - u) * (h01 - h11) + (1 - v) * (h10 - h11);
      };
      this._groundHeight = height;
      const x0 = ox, x1 = ox + (cols - 1) * cell, y0 = oy, y1 = oy + (rows - 1) * cell;
      const points = [];
      const segment = (ax, ay, bx, by) => {
        const n = Math.max(1, Math.round(Math.hypot(bx - ax, by - ay) / (cell / 2)));
        for (let i = 0; i < n; i++) {
          const p = i / n, q = (i + 1) / n;
          const px = ax + (bx - ax) * p, py = ay + (by - ay) * p, qx = ax + (bx - ax) * q, qy = ay + (by - ay) * q;
          points.push(px, py, height(px, py) + 0.0015, qx, qy, height(qx, qy) + 0.0015);
        }
      };
      for (let x = Math.ceil(x0); x <= x1; x++) segment(x, y0, x, y1);
      for (let y = Math.ceil(y0); y <= y1; y++) segment(x0, y, x1, y);
      const lines = new THREE.BufferGeometry();
      lines.setAttribute('position', new THREE.BufferAttribute(new Float32Array(points), 3));
      this._add(new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ color: 0x4b4a44, transparent: true, opacity: 0.55 })));
    }

    _fitnessText(result) {
      if (!result || !result.fitness || typeof result.fitness.total !== 'number') return '—';
      let text = result.fitness.total.toFixed(4);
      if (result.fell) text += ', fell at ' + fmt(result.fall_time_s, 2) + ' s';
      return text;
    }

    _fitnessTitle(result) {
      if (!result || !result.fitness) return 'the trace has no result line';
      const f = result.fitness;
      return 'total ' + fmt(f.total, 4) + ' (lower is better)\ntilt pitch ' + fmt(f.tilt_pitch, 4) + ' rad, roll ' +
        fmt(f.tilt_roll, 4) + ' rad\nvelocity shortfall ' + fmt(f.velocity_shortfall, 3) + ' m/s\ndistance ' +
        fmt(result.distance_m, 3) + ' m' + (result.fell ? ', fell at ' + fmt(result.fall_time_s, 2) + ' s' : ', no fall');
    }

    // --- frames -------------------------------------------------------------------------------

    _show(i) {
      const f = this.data.frames;
      const p = f.poses[i];
      this.frame = i;
      for (let l = 0; l < this._links.length; l++) {
        const o = 7 * l, g = this._links[l];
        g.position.set(p[o], p[o + 1], p[o + 2]);
        g.quaternion.set(p[o + 3], p[o + 4], p[o + 5], p[o + 6]);
      }
      const forces = f.sole[i];
      let left = 0, right = 0;
      this._sensors.forEach((s) => {
        const force = forces[s.index] || 0;
        if (s.left) left += force; else right += force;
        const visible = force > CONTACT_MIN_N;
        s.mesh.visible = visible;
        if (!visible) return;
        const o = 7 * s.link;
        this._tmpQ.set(p[o + 3], p[o + 4], p[o + 5], p[o + 6]);
        this._tmp.copy(s.position).applyQuaternion(this._tmpQ);
        s.mesh.position.set(p[o] + this._tmp.x, p[o + 1] + this._tmp.y, p[o + 2] + this._tmp.z);
        const a = Math.min(1, force / CONTACT_FULL_N);
        s.mesh.scale.setScalar(0.005 + 0.009 * Math.sqrt(a));
        s.mesh.material.color.copy(this._cold).lerp(this._hot, a);
      });

      // Camera and sun follow the torso.
      const torso = new THREE.Vector3(p[0], p[1], this._targetZ(f.poses[0][2]));
      if (this.follow) {
        const delta = torso.clone().sub(this.controls.target);
        this.controls.target.add(delta);
        this.camera.position.add(delta);
        this.controls.update();
      }
      this._placeSun(torso);

      const c = this._cells;
      c.time.textContent = fmt(f.t[i], 2) + ' s';
      c.distance.textContent = fmt(f.x[i] - this._x0, 3) + ' m';
      c.pitch.textContent = fmt(f.pitch[i] * 180 / Math.PI, 1) + '°';
      c.roll.textContent = fmt(f.roll[i] * 180 / Math.PI, 1) + '°';
      c.soles.textContent = 'L ' + fmt(left, 1) + ' · R ' + fmt(right, 1) + ' N';
      this.timeLabel.textContent = fmt(f.t[i], 2) + ' / ' + fmt(f.t[f.t.length - 1], 2) + ' s';
      if (Number(this.slider.value) !== i) this.slider.value = i;
      this._dirty = true;
    }

    _render() {
      if (!this.renderer || this._disposed) return;
      this.renderer.render(this.scene, this.camera);
      this._dirty = false;
    }

    _loop(now) {
      if (this._disposed) return;
      this._raf = requestAnimationFrame(this._loop);
      try {
        // At most half a second a step: slow (software) rendering still plays in real time.
        const dt = this._last === null ? 0 : Math.min(0.5, Math.max(0, (now - this._last) / 1000));
        this._last = now;
        if (this.playing && this.data) {
          const t = this.data.frames.t, end = t[t.length - 1];
          if (this._hold > 0) {
            this._hold -= dt;
            if (this._hold <= 0) { this._time = t[0]; this._show(0); }
          } else {
            this._time += dt * this.speed;
            if (this._time >= end) {
              this._time = end;
              if (this.loop) this._hold = END_HOLD_S;
              else this.pause();
            }
            const i = lowerBound(t, this._time);
            if (i !== this.frame) this._show(i);
          }
        }
        if (this._dirty) {
          this._render();
          if (this.data && !this.ready) this.ready = true;
        }
      } catch (e) {
        this._error(e && e.message || e);
      }
    }

    // --- the public controls ------------------------------------------------------------------

    seek(i) {
      if (!this.data) return this.frame;
      try {
        i = Math.max(0, Math.min(this.frames - 1, Math.round(Number(i) || 0)));
        this._hold = 0;
        this._time = this.data.frames.t[i];
        this._show(i);
        this._render();
        this.ready = true;
      } catch (e) {
        this._error(e && e.message || e);
      }
      return this.frame;
    }

    /** Shows the moment the fall begins; returns the frame, or the current one when the walk did not fall. */
    seekFall() {
      const t = this.data ? this._fallOnset(this.data.result) : null;
      return t === null ? this.frame : this.seekTime(t);
    }

    _fallOnset(result) {
      if (!result || !result.fell || !result.fall || typeof result.fall.onset_s !== 'number') return null;
      return result.fall.onset_s;
    }

    seekTime(seconds) {
      if (!this.data) return this.frame;
      return this.seek(lowerBound(this.data.frames.t, Number(seconds)));
    }

    play() {
      if (!this.data || !this.renderer || this._disposed) return;
      if (this.frame >= this.frames - 1 && !this._hold) { this._time = this.data.frames.t[0]; this._show(0); }
      this.playing = true;
      this._last = null;
      this.playButton.textContent = '❚❚';
    }

    pause() {
      this.playing = false;
      this._hold = 0;
      this.playButton.textContent = '▶';
    }

    toggle() {
      if (this.playing) this.pause(); else this.play();
    }

    setSpeed(speed) {
      if (SPEEDS.indexOf(speed) < 0) { this._error('speed ' + speed + ' is not one of ' + SPEEDS.join(', ')); return; }
      this.speed = speed;
      this.speedSelect.value = String(speed);
    }

    setFollow(on) {
      this.follow = !!on;
      this.followBox.checked = this.follow;
      if (this.follow && this.data) this._show(this.frame);
    }

    dispose() {
      if (this._disposed) return;
      this._disposed = true;
      this.playing = false;
      if (this._raf) cancelAnimationFrame(this._raf);
      if (this._keyTarget) this._keyTarget.removeEventListener('keydown', this._onKey);
      if (this._resizeObserver) this._resizeObserver.disconnect();
      if (this._onWindowResize) global.removeEventListener('resize', this._onWindowResize);
      if (this.renderer) {
        this._clearWalk();
        this.controls.dispose();
        this.renderer.dispose();
        const gl = this.renderer.getContext();
        const lose = gl && gl.getExtension('WEBGL_lose_context');
        if (lose) lose.loseContext();
      }
      this.container.textContent = '';
      this.container.classList.remove('er-root');
    }
  }

  global.ErosReplay = {
    SPEEDS: SPEEDS,
    dom: { el: el, fmt: fmt },  // shared with dashboard.js
    create: function (container, data, options) {
      if (!container || !container.appendChild) throw new Error('ErosReplay.create: no container element');
      return new Viewer(container, data || null, options || {});
    },
  };
})(typeof window !== 'undefined' ? window : this);
