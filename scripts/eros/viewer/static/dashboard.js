/* The page of scripts/dashboard.py: polls /api/state, draws one panel per run (Fig. 8's
   curves, the best's genes, the counters and the best's walk in an ErosReplay viewer) and
   loads each run's replay from /api/replay when the best changes. docs/viewer.md.

   Test hook: window.erosDashboard = { runs: [{file, run_id, generations (generation events
   shown), best_total, replay_ready (the current best's walk is loaded in the panel's viewer),
   status, generation}], updates (successful polls), errors, files }. */
(function () {
  'use strict';

  const config = window.erosDashboardConfig || {};
  const POLL_MS = Math.max(200, 1000 * (config.poll_s || 2));
  const MAX_VIEWERS = 8;          // 3D views alive at once (a browser allows only so many WebGL contexts)
  const MAX_ERRORS = 100;

  const hook = { runs: [], updates: 0, errors: [], files: [], version: null };
  window.erosDashboard = hook;
  (window.__erosEarlyErrors || []).forEach((m) => hook.errors.push(m));
  if (typeof window.ErosReplay === 'undefined') {  // served together: this is a broken install
    hook.errors.push('replay.js did not load');
    document.body.textContent = 'eros dashboard: replay.js did not load (see the dashboard\'s stderr)';
    return;
  }
  // replay.js (loaded first by the page) gives the small DOM and number helpers.
  const { el, fmt } = window.ErosReplay.dom;

  function error(message) {
    const text = String(message);
    if (hook.errors[hook.errors.length - 1] === text) return;
    if (hook.errors.length < MAX_ERRORS) hook.errors.push(text);
    console.error('dashboard: ' + text);
  }
  window.addEventListener('unhandledrejection', (e) => error(e.reason && e.reason.message || e.reason));


  function duration(s) {
    if (s < 90) return Math.round(s) + ' s';
    if (s < 5400) return Math.round(s / 60) + ' min';
    return (s / 3600).toFixed(1) + ' h';
  }

  // --- charts ---------------------------------------------------------------------------------

  function niceStep(span, count) {
    const raw = span / Math.max(1, count);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }

  function ticks(lo, hi, count) {
    const step = niceStep(hi - lo, count);
    const out = [];
    for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return { values: out, step: step };
  }

  function tickText(v, step) {
    const digits = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
    return v.toFixed(digits);
  }

  /* A line chart on a canvas: draw({x, series: [{label, colour, values, dash, width, tip}],
     xLabel, yLabel, yRange}); hovering shows the values at the nearest x. */
  class Chart {
    constructor(parent, height) {
      this.box = el('div', 'db-chart', parent);
      this.box.style.height = height + 'px';
      this.canvas = el('canvas', null, this.box);
      this.spec = null;
      this.hover = null;
      this.canvas.addEventListener('mousemove', (e) => this._move(e));
      this.canvas.addEventListener('mouseleave', () => { this.hover = null; this._paint(); });
      if (typeof ResizeObserver === 'function') new ResizeObserver(() => this._paint()).observe(this.box);
    }

    draw(spec) {
      this.spec = spec;
      this._paint();
    }

    _move(e) {
      if (!this.spec || !this._frame) return;
      const rect = this.canvas.getBoundingClientRect();
      const px = e.clientX - rect.left;
      const { x0, x1, left, width } = this._frame;
      const xs = this.spec.x;
      const value = x0 + (px - left) / width * (x1 - x0);
      let best = 0;
      for (let i = 1; i < xs.length; i++) if (Math.abs(xs[i] - value) < Math.abs(xs[best] - value)) best = i;
      if (best !== this.hover) { this.hover = best; this._paint(); }
    }

    _paint() {
      try {
        this._paintUnsafe();
      } catch (e) {
        error('chart: ' + (e && e.message || e));
      }
    }

    _paintUnsafe() {
      const ratio = window.devicePixelRatio || 1;
      const w = this.box.clientWidth, h = this.box.clientHeight;
      if (w < 10 || h < 10) return;
      if (this.canvas.width !== Math.round(w * ratio) || this.canvas.height !== Math.round(h * ratio)) {
        this.canvas.width = Math.round(w * ratio);
        this.canvas.height = Math.round(h * ratio);
        this.canvas.style.width = w + 'px';
        this.canvas.style.height = h + 'px';
      }
      const ctx = this.canvas.getContext('2d');
      ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
      ctx.clearRect(0, 0, w, h);
      ctx.font = '11px system-ui, sans-serif';
      const spec = this.spec;
      if (!spec || !spec.x.length) {
        ctx.fillStyle = '#6b7580';
        ctx.fillText(spec && spec.empty || 'no generations yet', 12, h / 2);
        this._frame = null;
        return;
      }

      // The legend, wrapped, on top.
      const items = spec.series.map((s) => ({ s: s, w: ctx.measureText(s.label).width + 26 }));
      let lx = 50, ly = 12;
      const placed = [];
      for (const item of items) {
        if (lx + item.w > w - 6 && lx > 50) { lx = 50; ly += 15; }
        placed.push([item, lx, ly]);
        lx += item.w;
      }
      const top = ly + 12, left = 50, right = w - 10, bottom = h - 30;
      const width = right - left, height = bottom - top;
      if (width < 20 || height < 20) return;

      // Ranges.
      const xs = spec.x;
      let x0 = xs[0], x1 = xs[xs.length - 1];
      if (x1 <= x0) { x0 -= 1; x1 += 1; }
      let y0, y1;
      if (spec.yRange) {
        [y0, y1] = spec.yRange;
      } else {
        y0 = Infinity; y1 = -Infinity;
        for (const s of spec.series) {
          for (const v of s.values) {
            if (typeof v !== 'number' || !isFinite(v) || (s.cap !== undefined && v > s.cap)) continue;
            if (v < y0) y0 = v;
            if (v > y1) y1 = v;
          }
        }
        if (!isFinite(y0)) { y0 = 0; y1 = 1; }
        if (y0 >= 0 && y0 < 0.5 * y1) y0 = 0;
        const pad = (y1 - y0) * 0.06 || Math.abs(y1) * 0.1 || 0.1;
        y1 += pad;
        if (y0 !== 0) y0 -= pad;
      }
      const X = (v) => left + (v - x0) / (x1 - x0) * width;
      const Y = (v) => bottom - (v - y0) / (y1 - y0) * height;
      this._frame = { x0: x0, x1: x1, left: left, width: width };

      // Grid and axes.
      ctx.strokeStyle = '#e3e7ec';
      ctx.fillStyle = '#56606c';
      ctx.lineWidth = 1;
      const yt = ticks(y0, y1, Math.max(2, Math.floor(height / 38)));
      ctx.textAlign = 'right';
      ctx.textBaseline = 'middle';
      for (const v of yt.values) {
        const y = Math.round(Y(v)) + 0.5;
        ctx.beginPath(); ctx.moveTo(left, y); ctx.lineTo(right, y); ctx.stroke();
        ctx.fillText(tickText(v, yt.step), left - 5, y);
      }
      const xt = ticks(x0, x1, Math.max(2, Math.floor(width / 70)));
      const xstep = Math.max(1, xt.step);
      ctx.textAlign = 'center';
      ctx.textBaseline = 'top';
      for (let v = Math.ceil(x0 / xstep) * xstep; v <= x1 + 1e-9; v += xstep) {
        const x = Math.round(X(v)) + 0.5;
        ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, bottom); ctx.stroke();
        ctx.fillText(tickText(v, xstep), x, bottom + 4);
      }
      ctx.strokeStyle = '#9aa3ad';
      ctx.strokeRect(left + 0.5, top + 0.5, width, height);
      ctx.fillText(spec.xLabel || '', left + width / 2, bottom + 16);
      if (spec.yLabel) {
        ctx.save();
        ctx.translate(11, top + height / 2);
        ctx.rotate(-Math.PI / 2);
        ctx.textBaseline = 'middle';
        ctx.fillText(spec.yLabel, 0, 0);
        ctx.restore();
      }

      // The lines, clipped to the frame.
      ctx.save();
      ctx.beginPath();
      ctx.rect(left, top, width, height);
      ctx.clip();
      for (const s of spec.series) {
        ctx.strokeStyle = s.colour;
        ctx.lineWidth = s.width || 1.5;
        ctx.setLineDash(s.dash || []);
        ctx.beginPath();
        let on = false;
        s.values.forEach((v, i) => {
          if (typeof v !== 'number' || !isFinite(v)) { on = false; return; }
          const px = X(xs[i]), py = Y(Math.min(v, y1 + (y1 - y0)));
          if (on) ctx.lineTo(px, py); else ctx.moveTo(px, py);
          on = true;
        });
        ctx.stroke();
        if (xs.length === 1) {
          ctx.fillStyle = s.colour;
          ctx.beginPath(); ctx.arc(X(xs[0]), Y(s.values[0]), 2.5, 0, 2 * Math.PI); ctx.fill();
        }
      }
      ctx.setLineDash([]);
      ctx.restore();

      // The legend.
      ctx.textAlign = 'left';
      ctx.textBaseline = 'middle';
      for (const [item, px, py] of placed) {
        ctx.strokeStyle = item.s.colour;
        ctx.lineWidth = item.s.width || 1.5;
        ctx.setLineDash(item.s.dash || []);
        ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(px + 18, py); ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = '#2b333c';
        ctx.fillText(item.s.label, px + 22, py);
      }

      // The values at the hovered generation.
      if (this.hover !== null && this.hover < xs.length) {
        const i = this.hover, x = Math.round(X(xs[i])) + 0.5;
        ctx.strokeStyle = 'rgba(0,0,0,0.35)';
        ctx.beginPath(); ctx.moveTo(x, top); ctx.lineTo(x, bottom); ctx.stroke();
        const lines = [(spec.xLabel || 'x') + ' ' + xs[i]].concat(spec.series.map((s) => s.label + ': ' +
          (s.tip ? s.tip(i) : fmt(s.values[i], 4))));
        const tw = Math.max(...lines.map((t) => ctx.measureText(t).width)) + 12, th = lines.length * 14 + 8;
        let bx = x + 8;
        if (bx + tw > right) bx = x - 8 - tw;
        const by = top + 4;
        ctx.fillStyle = 'rgba(255,255,255,0.93)';
        ctx.strokeStyle = '#9aa3ad';
        ctx.fillRect(bx, by, tw, th);
        ctx.strokeRect(bx + 0.5, by + 0.5, tw, th);
        ctx.fillStyle = '#1d232b';
        lines.forEach((t, k) => ctx.fillText(t, bx + 6, by + 11 + 14 * k));
      }
    }
  }

  const GENE_COLOURS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f',
    '#bcbd22', '#17becf', '#393b79', '#ad494a', '#637939', '#8c6d31', '#7b4173', '#3182bd'];

  // --- 3D views ---------------------------------------------------------------------------------

  const liveViewers = [];   // panels with a viewer, the least recently used first

  function touch(panel) {
    const i = liveViewers.indexOf(panel);
    if (i >= 0) liveViewers.splice(i, 1);
    liveViewers.push(panel);
  }

  // --- a run's panel ----------------------------------------------------------------------------

  class Panel {
    constructor(key, parent) {
      this.key = key;
      this.root = el('section', 'db-panel', parent);
      const head = el('div', 'db-panel-head', this.root);
      this.title = el('h2', null, head);
      this.badge = el('span', 'db-badge', head);
      this.stats = el('div', 'db-stats', this.root);
      this.bestLine = el('div', 'db-best', this.root);
      this.fitness = new Chart(this.root, 230);
      this.genes = new Chart(this.root, 170);
      this.viewBox = el('div', 'db-viewer', this.root);
      this.placeholder = el('div', 'db-viewer-placeholder', this.viewBox, 'the best\'s walk appears here once it is replayed');
      this.replayLine = el('div', 'db-replay', this.root);
      this.viewer = null;
      this.loadedToken = null;
      this.fetching = null;
      this.seriesKey = null;
      this.wantViewer = Array.from(panels.values()).filter((p) => p.wantViewer).length < MAX_VIEWERS;
      this.root.addEventListener('pointerdown', () => { if (this.viewer) touch(this); });
    }

    update(run) {
      this.run = run;
      this.title.textContent = run.file_name + ' · run ' + run.run_id;
      this.title.title = run.file + ' (run ' + run.run_id + ', seed ' + run.seed + ', ' + run.algorithm + ')';
      let status = run.status;
      this.badge.textContent = status;
      this.badge.className = 'db-badge db-' + status;
      const gens = run.series.g.length;
      const total = run.generations_total;
      const quiet = run.status === 'running' && run.quiet_s > 120 ? ' · no new events for ' + duration(run.quiet_s) : '';
      const rate = typeof run.rate_recent === 'number' ? fmt(run.rate_recent, 1) + ' evaluations/s'
        : typeof run.rate_process === 'number' ? fmt(run.rate_process, 1) + ' evaluations/s' : '— evaluations/s';
      this.stats.textContent = 'generation ' + (run.generation === null ? '—' : run.generation) +
        (typeof total === 'number' ? ' / ' + total : '') + ' · ' + run.evaluations + ' evaluations · ' + rate +
        (typeof run.rate_process === 'number' && typeof run.rate_recent === 'number'
          ? ' (process: ' + fmt(run.rate_process, 1) + ')' : '') + quiet;
      this.stats.title = 'seed ' + run.seed + ', ' + run.algorithm + (run.started_utc ? ', started ' + run.started_utc : '') +
        '\nevaluations/s: over the last generation events (process: the events\' evaluations_per_s)';
      const b = run.best;
      if (b) {
        const n = run.series.g.length - 1;
        this.bestLine.textContent = 'best f = ' + fmt(b.total, 4) + ' (stability ' + fmt(run.series.stability[n], 4) +
          ', speed ' + fmt(run.series.speed[n], 4) + ') · ' + fmt(b.distance_m, 2) + ' m · ' +
          (b.fell ? 'fell' : 'no fall') + ' · found in generation ' + b.generation_found;
      } else {
        this.bestLine.textContent = 'waiting for generation 0';
      }

      const s = run.series;
      const seriesKey = s.g.length + ':' + s.g[s.g.length - 1] + ':' + s.total[s.total.length - 1];
      if (seriesKey !== this.seriesKey) {
        this.seriesKey = seriesKey;
        this._drawCharts(run);
      }
      this._replay(run);
    }

    _drawCharts(run) {
      const s = run.series;
      // The population's mean starts far above the best: past 1.5 x the best's worst it is
      // clipped (the hover box gives its values), so the best's curves keep the height.
      const cap = 1.5 * s.total.reduce((m, v) => (isFinite(v) && v < 1e5 && v > m ? v : m), 1e-9);
      this.fitness.draw({
        x: s.g, xLabel: 'generation', yLabel: 'fitness (lower is better)',
        series: [
          { label: 'total f', colour: '#111', values: s.total, width: 2 },
          { label: 'stability ε1·σ̄pitch + ε2·σ̄roll', colour: '#1f77b4', values: s.stability },
          { label: 'speed ε3·v̄′', colour: '#d62728', values: s.speed },
          { label: 'population mean f', colour: '#7f7f7f', values: s.mean, dash: [5, 4], cap: cap },
        ],
      });
      const genes = run.genes;
      this.genes.draw({
        x: s.g, xLabel: 'generation', yLabel: 'gene in its range', yRange: [-0.05, 1.05],
        series: genes.map((gene, k) => {
          const span = gene.max - gene.min;
          const values = s.genome.map((genome) => span > 0 ? (genome[k] - gene.min) / span : 0.5);
          return { label: gene.name, colour: GENE_COLOURS[k % GENE_COLOURS.length], values: values, width: 1.3,
            dash: k >= GENE_COLOURS.length ? [4, 3] : [],
            tip: (i) => fmt(values[i], 3) + ' (' + fmt(s.genome[i][k], 4) + ' in [' + gene.min + ', ' + gene.max + '])' };
        }),
      });
    }

    // The replay line, and (unless mayFetch is false) the walk fetched when a new one is ready.
    _replay(run, mayFetch) {
      const r = run.replay;
      let text = '', bad = false;
      if (!r) {
        text = run.best ? '' : 'the walk is replayed once generation 0 is in';
      } else {
        if (r.ready) {
          text = 'walk: the best of generation ' + r.generation;
          if (r.token !== this.loadedToken && this.wantViewer && r.token !== this.unloadable) text += ' (loading…)';
        }
        if (r.pending === 'running') text += (text ? ' · ' : '') + 'replaying the best of generation ' + r.pending_generation + '…';
        else if (r.pending === 'queued') text += (text ? ' · ' : '') + 'queued: the best of generation ' + r.pending_generation;
        if (r.message) { text += (text ? ' · ' : '') + r.message; bad = true; }
      }
      this.replayLine.textContent = text;
      this.replayLine.classList.toggle('db-bad', bad);
      const fresh = r && r.ready && r.token !== this.loadedToken && r.token !== this.fetching && r.token !== this.unloadable;
      if (mayFetch !== false && fresh && this.wantViewer) {
        this._fetch(r.token);
      }
      if (!this.viewer && r && r.ready && !this.wantViewer) this._offer();
    }

    _offer() {
      if (this.offerButton) return;
      this.placeholder.textContent = '';
      this.offerButton = el('button', 'db-show', this.placeholder, 'show the best\'s walk');
      this.offerButton.type = 'button';
      this.offerButton.addEventListener('click', () => {
        this.wantViewer = true;
        this.offerButton.remove();
        this.offerButton = null;
        this.placeholder.textContent = 'loading the walk…';
        if (this.run && this.run.replay && this.run.replay.ready) this._fetch(this.run.replay.token);
      });
    }

    async _fetch(token) {
      this.fetching = token;
      const url = '/api/replay?file=' + this.run.file_index + '&run=' + encodeURIComponent(this.run.run_id) +
        '&token=' + encodeURIComponent(token);
      try {
        const response = await fetch(url, { cache: 'no-store' });
        if (response.status === 204) return;  // replaced by a newer walk meanwhile: the next poll says
        if (!response.ok) throw new Error('the server answered ' + response.status);
        const data = await response.json();
        if (!this.root.isConnected) return;
        this._ensureViewer();
        if (this.viewer.load(data)) this.loadedToken = token;
        else this.unloadable = token;  // the viewer says why (no WebGL, bad data): not fetched again
        for (const m of this.viewer.errors) error(this.key + ': ' + m);
      } catch (e) {
        error('replay of ' + this.key + ': ' + (e && e.message || e));
      } finally {
        if (this.fetching === token) this.fetching = null;
        if (this.root.isConnected) this._replay(this.run, false);
        publishHook();
      }
    }

    _ensureViewer() {
      if (this.viewer) { touch(this); return; }
      while (liveViewers.length >= MAX_VIEWERS) liveViewers[0]._releaseViewer();
      this.placeholder.remove();
      this.viewer = ErosReplay.create(this.viewBox, null, { autoplay: true, loop: true, offset: [0.62, -0.9, 0.14] });
      touch(this);
    }

    _releaseViewer() {
      const i = liveViewers.indexOf(this);
      if (i >= 0) liveViewers.splice(i, 1);
      if (!this.viewer) return;
      this.viewer.dispose();
      this.viewer = null;
      this.loadedToken = null;
      this.wantViewer = false;
      this.viewBox.appendChild(this.placeholder);
      this._offer();
    }

    remove() {
      this._releaseViewer();
      this.root.remove();
    }

    hookEntry() {
      const run = this.run, r = run.replay;
      return {
        file: run.file, run_id: run.run_id, generations: run.series.g.length,
        best_total: run.best ? run.best.total : null,
        // the current best's walk is in the viewer (not an older best's while the new one is replayed)
        replay_ready: !!(r && r.ready && this.viewer && this.viewer.ready && this.loadedToken === r.token &&
          r.token === run.best_token),
        status: run.status, generation: run.generation,
      };
    }
  }

  // --- the page ---------------------------------------------------------------------------------

  const panels = new Map();
  const panelBox = document.getElementById('db-panels');
  const fileBox = document.getElementById('db-files');
  const summary = document.getElementById('db-summary');
  const connection = document.getElementById('db-connection');
  let version = -1;
  let lastState = null;

  function publishHook() {  // in the server's order: by file, then run
    const order = lastState ? lastState.runs.map((r) => panels.get(r.key)).filter((p) => p) : [];
    hook.runs = order.map((p) => p.hookEntry());
  }

  function renderFiles(state) {
    fileBox.textContent = '';
    if (state.replays) el('div', 'db-file db-warn', fileBox, state.replays);
    for (const f of state.files) {
      if (f.status === 'ok' && !f.errors.length && !f.message) continue;
      const box = el('div', 'db-file' + (f.status === 'error' || f.errors.length ? ' db-bad' : ' db-wait'), fileBox);
      if (f.message) el('div', null, box, f.message);
      for (const e of f.errors) el('div', null, box, e);
      if (f.error_count > f.errors.length) el('div', null, box, '… and ' + (f.error_count - f.errors.length) + ' more bad lines');
    }
  }

  function render(state) {
    lastState = state;
    renderFiles(state);
    const seen = new Set();
    for (const run of state.runs) {
      seen.add(run.key);
      let panel = panels.get(run.key);
      if (!panel) {
        panel = new Panel(run.key, panelBox);
        panels.set(run.key, panel);
      }
      panel.update(run);
    }
    for (const [key, panel] of panels) {
      if (!seen.has(key)) { panel.remove(); panels.delete(key); }
    }
    // Keep the panels in the server's order (file, then run).
    state.runs.forEach((run) => panelBox.appendChild(panels.get(run.key).root));
    if (!state.runs.length && !fileBox.childNodes.length) el('div', 'db-file db-wait', fileBox, 'no runs yet');
    const running = state.runs.filter((r) => r.status === 'running').length;
    summary.textContent = state.runs.length + ' run' + (state.runs.length === 1 ? '' : 's') + ' in ' + state.files.length +
      ' file' + (state.files.length === 1 ? '' : 's') + (running ? ' · ' + running + ' running' : '');
    hook.files = state.files.map((f) => ({ path: f.path, status: f.status, message: f.message, errors: f.errors }));
    hook.version = state.version;
    publishHook();
  }

  async function poll() {
    try {
      const response = await fetch('/api/state?since=' + version, { cache: 'no-store' });
      if (!response.ok) throw new Error('the dashboard server answered ' + response.status);
      const state = await response.json();
      if (!state.unchanged) {
        render(state);
        version = state.version;
      } else if (lastState) {
        for (const panel of panels.values()) panel._replay(panel.run);  // retries a walk that did not load
        publishHook();
      }
      hook.updates += 1;
      connection.textContent = 'updated ' + new Date().toLocaleTimeString();
      connection.className = '';
    } catch (e) {
      error('poll: ' + (e && e.message || e));
      connection.textContent = 'no answer from the dashboard server (stopped?): retrying';
      connection.className = 'db-bad';
    } finally {
      setTimeout(poll, POLL_MS);
    }
  }

  poll();
})();
