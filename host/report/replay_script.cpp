#include "host/report/replay_script.h"

namespace couplet::report {
namespace {

constexpr const char* kScript = R"js(
(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('cp-data').textContent);
  var map = document.querySelector('.cp-map');
  var NS = map.namespaceURI, U = D.unit, q = D.q;
  var markers = Array.prototype.slice.call(document.querySelectorAll('#cp-agent-layer .cp-agent'));
  var gantt = document.querySelector('.cp-gantt');
  var ganttWrap = document.getElementById('cp-gantt-wrap');
  var cursor = document.getElementById('cp-gantt-cursor');
  var column = document.getElementById('cp-gantt-col');
  var slider = document.getElementById('cp-slider');
  var timeText = document.getElementById('cp-time');
  var playButton = document.getElementById('cp-play');
  var speed = document.getElementById('cp-speed');
  var liveRows = Array.prototype.slice.call(document.querySelectorAll('#cp-live tr[data-agent]'));
  var left = parseFloat(gantt.getAttribute('data-left'));
  var pps = parseFloat(gantt.getAttribute('data-pps'));
  var now = 0, playing = false, last = null;
  var whole = false, span = 60, kindOn = {}, agentOn = D.agents.map(function () { return true; });

  /* Unpacking (the format is in docs/report.md): times are counts of q seconds. */
  D.agents.forEach(function (a) {
    var legs = [], L = a.legs, t = 0, to = a.start, lm = a.lm, li = 0, model = a.group, i;
    for (i = 0; i < L.length;) {
      var t0 = t + L[i++], d = L[i++], from = to;
      if (d < 0) { d = -d - 1; from = L[i++]; }
      to = L[i++];
      if (li < lm.length && lm[li][0] === legs.length) model = lm[li++][1];
      legs.push([t0 * q, (t0 + d) * q, from, to, model]);
      t = t0 + d;
    }
    var segs = [], S = a.segs;
    for (i = 0, t = 0; i < S.length; i += 2) { t += S[i]; segs.push([t * q, D.duration, S[i + 1], '']); }
    for (i = 0; i + 1 < segs.length; ++i) segs[i][1] = segs[i + 1][0];
    a.partners.forEach(function (p) { segs[p[0]][3] = p[1]; });
    var marks = [], M = a.marks;
    for (i = 0, t = 0; i < M.length; i += 3) { t += M[i]; marks.push([t * q, M[i + 1], M[i + 2]]); }
    a.legs = legs; a.segs = segs; a.marks = marks;
  });
  var links = [];
  (function () {
    for (var i = 0, t = 0, K = D.links; i < K.length; i += 5) {
      t += K[i + 2];
      links.push([K[i], K[i + 1], t * q, K[i + 3] < 0 ? -1 : (t + K[i + 3]) * q, (t + K[i + 4]) * q]);
    }
  })();

  function lastAtOrBefore(list, t) {
    var lo = 0, hi = list.length - 1, k = -1;
    while (lo <= hi) {
      var mid = (lo + hi) >> 1;
      if (list[mid][0] <= t) { k = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return k;
  }
  /* Linear between depart and arrive; at rest on the region arrived at. */
  function place(a, t) {
    var R = D.regions, k = lastAtOrBefore(a.legs, t), x, y, where;
    if (k < 0) {
      x = R[a.start][1]; y = R[a.start][2]; where = R[a.start][0];
    } else {
      var l = a.legs[k], p = R[l[2]], r = R[l[3]];
      if (t >= l[1] || l[1] <= l[0]) {
        x = r[1]; y = r[2]; where = r[0];
      } else {
        var f = (t - l[0]) / (l[1] - l[0]);
        x = p[1] + f * (r[1] - p[1]); y = p[2] + f * (r[2] - p[2]);
        where = p[0] + ' \u2192 ' + r[0];
      }
    }
    return { x: x + a.off[0], y: y + a.off[1], where: where };
  }
  /* On leg l at time t (inside it), whatever other legs share the instant. */
  function along(a, l, t) {
    var p = D.regions[l[2]], r = D.regions[l[3]];
    var f = l[1] > l[0] ? Math.min(Math.max((t - l[0]) / (l[1] - l[0]), 0), 1) : 1;
    return { x: p[1] + f * (r[1] - p[1]) + a.off[0], y: p[2] + f * (r[2] - p[2]) + a.off[1] };
  }
  function segmentAt(a, t) {
    var k = lastAtOrBefore(a.segs, t);
    return a.segs[Math.max(k, 0)];
  }
  /* An engagement [elected, released); one still open at the end shows to the last instant. */
  function active(l) {
    return l[0] >= 0 && now >= l[2] && (now < l[4] || (l[4] >= D.duration && now <= l[4]));
  }
  function colour(a, state) { return state === 0 ? a.color : D.states[state][1]; }
  function el(name, attrs, parent) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function xy(p) { return p.x.toFixed(2) + ',' + p.y.toFixed(2); }
  function secs(t) { return String(Math.round(t * 1000) / 1000); }
  /* Shown in full, fading with age over the window, or hidden (null). */
  function opacityAt(t) {
    if (whole) return 1;
    var age = now - t;
    return age < 0 || age > span ? null : 1 - 0.75 * age / span;
  }

  /* Failure marks, one element per mark built here from the data. */
  var markLayer = document.getElementById('cp-mark-layer'), allMarks = [];
  D.agents.forEach(function (a, i) {
    a.marks.forEach(function (m) {
      var p = place(a, m[0]), r = U * 0.28, kind = D.kinds[m[1]] || ['model', '#9b4dca'];
      var g = el('g', { 'class': 'mark', 'data-kind': kind[0], 'data-agent': a.id, 'data-t': secs(m[0]) }, markLayer);
      el('title', {}, g).textContent = 't=' + secs(m[0]) + ' s: ' + m[2];
      if (kind[0] === 'break' || kind[0] === 'crash')
        el('path', { d: 'M' + (p.x - r) + ' ' + (p.y - r) + 'L' + (p.x + r) + ' ' + (p.y + r) + 'M' + (p.x + r) +
                        ' ' + (p.y - r) + 'L' + (p.x - r) + ' ' + (p.y + r),
                     stroke: kind[1], 'stroke-width': U * 0.12, 'stroke-linecap': 'round' }, g);
      else
        el('path', { d: 'M' + p.x + ' ' + (p.y - r) + 'L' + (p.x + r) + ' ' + p.y + 'L' + p.x + ' ' + (p.y + r) +
                        'L' + (p.x - r) + ' ' + p.y + 'z',
                     fill: kind[1], stroke: '#ffffff', 'stroke-width': U * 0.04 }, g);
      allMarks.push({ el: g, t: m[0], agent: i, kind: kind[0], shown: undefined });
    });
  });
  allMarks.sort(function (x, y) { return x.t - y.t; });
  function show(item, o) {
    if (o === item.shown) return;
    item.shown = o;
    if (o === null) { item.el.setAttribute('display', 'none'); return; }
    item.el.removeAttribute('display');
    item.el.setAttribute('opacity', o.toFixed(2));
  }
  function updateMarks() {
    allMarks.forEach(function (m) {
      var o = agentOn[m.agent] && kindOn[m.kind] ? opacityAt(m.t) : null;
      show(m, o === null ? null : Math.round(o * 20) / 20);
    });
  }

  /* Paths: each agent's trail over the window, or the whole run cut at state changes. */
  var pathLayer = document.getElementById('cp-path-layer'), wholePaths = null;
  var trails = D.agents.map(function (a) {
    return el('polyline', { 'class': 'trail', 'data-agent': a.id, stroke: a.color,
                            'stroke-width': U * 0.11, 'stroke-opacity': '0.8' }, pathLayer);
  });
  function trailPoints(a, t0, t1) {
    var pts = [xy(place(a, t0))];
    for (var k = Math.max(lastAtOrBefore(a.legs, t0), 0); k < a.legs.length && a.legs[k][0] < t1; ++k) {
      var l = a.legs[k];
      if (l[0] > t0) pts.push(xy(along(a, l, l[0])));
      if (l[1] > t0 && l[1] < t1) pts.push(xy(along(a, l, l[1])));
    }
    pts.push(xy(place(a, t1)));
    return pts.join(' ');
  }
  function buildWholePaths() {
    wholePaths = D.agents.map(function (a) {
      var g = el('g', { 'class': 'whole', 'data-agent': a.id }, pathLayer), pieces = [];
      a.legs.forEach(function (l) {
        var cuts = [l[0]];
        for (var k = Math.max(lastAtOrBefore(a.segs, l[0]), 0); k < a.segs.length && a.segs[k][0] < l[1]; ++k)
          if (a.segs[k][0] > l[0]) cuts.push(a.segs[k][0]);
        cuts.push(l[1]);
        for (k = 0; k + 1 < cuts.length; ++k) {
          var st = segmentAt(a, cuts[k])[2], p0 = along(a, l, cuts[k]), p1 = along(a, l, cuts[k + 1]);
          var pc = pieces[pieces.length - 1];
          if (!pc || pc.st !== st || pc.model !== l[4] || pc.end !== xy(p0))
            pieces.push(pc = { st: st, model: l[4], pts: [xy(p0)] });
          pc.pts.push(pc.end = xy(p1));
        }
      });
      pieces.forEach(function (pc) {
        var normal = pc.st === 0;
        el('polyline', { 'class': 'path', 'data-agent': a.id, 'data-state': D.states[pc.st][0],
                         stroke: normal ? D.groups[pc.model][1] : D.states[pc.st][1],
                         'stroke-width': U * (normal ? 0.09 : 0.13), 'stroke-opacity': normal ? '0.75' : '0.9',
                         points: pc.pts.join(' ') }, g);
      });
      return g;
    });
  }
  function updatePaths() {
    if (whole && !wholePaths) buildWholePaths();
    D.agents.forEach(function (a, i) {
      var on = agentOn[i];
      if (wholePaths) wholePaths[i].setAttribute('display', whole && on ? 'inline' : 'none');
      trails[i].setAttribute('display', !whole && on ? 'inline' : 'none');
      if (!whole && on) trails[i].setAttribute('points', trailPoints(a, Math.max(0, now - span), now));
    });
  }

  /* Reply links: each at the moment its helper replied, over the window or the whole run. */
  var allLinks = null;
  function updateReplyLinks() {
    if (!map.classList.contains('show-links')) return;
    if (!allLinks) {
      var layer = document.getElementById('cp-links-all');
      allLinks = [];
      links.forEach(function (l) {
        if (l[0] < 0 || l[3] < 0) return;
        var a = place(D.agents[l[0]], l[3]), b = place(D.agents[l[1]], l[3]);
        allLinks.push({ l: l, t: l[3], shown: undefined,
                        el: el('line', { 'class': 'link', 'data-requester': D.agents[l[0]].id,
                                         'data-helper': D.agents[l[1]].id, x1: a.x, y1: a.y, x2: b.x, y2: b.y }, layer) });
      });
    }
    allLinks.forEach(function (k) {
      var o = agentOn[k.l[0]] || agentOn[k.l[1]] ? opacityAt(k.t) : null;
      show(k, o === null ? null : Math.round(o * 20) / 20);
    });
  }

  /* The engaged links and the agents, moved every frame. */
  var linkLayer = document.getElementById('cp-link-layer');
  var lines = links.map(function (l, k) {
    return el('line', { 'class': 'cp-link', 'data-link': k, visibility: 'hidden' }, linkLayer);
  });
  function setTime(t) {
    now = Math.min(Math.max(t, 0), D.duration);
    slider.value = String(now);
    timeText.textContent = 't = ' + now.toFixed(2) + ' s / ' + D.duration.toFixed(1) + ' s';
    var places = [], partners = D.agents.map(function () { return []; });
    links.forEach(function (l) {
      if (active(l)) {
        partners[l[0]].push(D.agents[l[1]].id);
        partners[l[1]].push(D.agents[l[0]].id);
      }
    });
    D.agents.forEach(function (a, i) {
      var p = place(a, now), s = segmentAt(a, now);
      places.push(p);
      var m = markers[i];
      m.setAttribute('transform', 'translate(' + p.x.toFixed(3) + ' ' + p.y.toFixed(3) + ')');
      m.querySelector('circle').setAttribute('fill', colour(a, s[2]));
      var row = liveRows[i];
      if (row) {
        row.children[0].firstChild.style.background = colour(a, s[2]);
        var with_ = partners[i].filter(function (id, k, all) { return all.indexOf(id) === k; });
        row.children[2].textContent = D.states[s[2]][0] + (with_.length ? ' (' + with_.join(', ') + ')' : '');
        row.children[3].textContent = p.where;
      }
    });
    links.forEach(function (l, k) {
      var line = lines[k];
      if (!active(l)) { if (line.getAttribute('visibility') !== 'hidden') line.setAttribute('visibility', 'hidden'); return; }
      var a = places[l[0]], b = places[l[1]];
      line.setAttribute('x1', a.x); line.setAttribute('y1', a.y);
      line.setAttribute('x2', b.x); line.setAttribute('y2', b.y);
      var replied = l[3] >= 0 && now >= l[3];
      line.setAttribute('stroke-dasharray', replied ? 'none' : (U * 0.2) + ' ' + (U * 0.15));
      line.setAttribute('stroke-opacity', replied ? '0.95' : '0.7');
      line.setAttribute('visibility', 'visible');
    });
    updateMarks();
    updatePaths();
    updateReplyLinks();
    var x = left + now * pps;
    cursor.setAttribute('x1', x); cursor.setAttribute('x2', x);
    column.setAttribute('x', left + Math.floor(now / D.tick + 1e-9) * D.tick * pps);
    if (playing && (x < ganttWrap.scrollLeft + left || x > ganttWrap.scrollLeft + ganttWrap.clientWidth - 40))
      ganttWrap.scrollLeft = Math.max(0, x - left - ganttWrap.clientWidth * 0.25);
  }

  function frame(ts) {
    if (!playing) return;
    if (last !== null) {
      var t = now + (ts - last) / 1000 * parseFloat(speed.value);
      if (t >= D.duration) { setTime(D.duration); stop(); return; }
      setTime(t);
    }
    last = ts;
    window.requestAnimationFrame(frame);
  }
  function play() {
    if (now >= D.duration) setTime(0);
    playing = true; last = null;
    playButton.textContent = '\u275a\u275a Pause';
    window.requestAnimationFrame(frame);
  }
  function stop() {
    playing = false;
    playButton.textContent = '\u25b6 Play';
  }

  /* The viewer's filters: kinds of mark, one agent or group, the window or the whole run. */
  var kindBoxes = Array.prototype.slice.call(document.querySelectorAll('.cp-kind'));
  var agentFilter = document.getElementById('cp-agent-filter');
  var wholeBox = document.getElementById('cp-whole-run');
  var windowSelect = document.getElementById('cp-window');
  function readFilters() {
    D.kinds.forEach(function (k) { kindOn[k[0]] = true; });
    kindBoxes.forEach(function (b) { kindOn[b.getAttribute('data-kind')] = b.checked; });
    var v = agentFilter.value, n = parseInt(v.slice(2), 10);
    agentOn = D.agents.map(function (a, i) {
      return v === '' || (v[0] === 'a' && i === n) || (v[0] === 'g' && a.group === n);
    });
    whole = wholeBox.checked;
    span = parseFloat(windowSelect.value);
    Array.prototype.forEach.call(document.querySelectorAll('.cp-gantt .mark'), function (m) {
      var i = D.agents.map(function (a) { return a.id; }).indexOf(m.getAttribute('data-agent'));
      var on = (i < 0 || agentOn[i]) && kindOn[m.getAttribute('data-kind')] !== false;
      m.setAttribute('display', on ? 'inline' : 'none');
    });
    setTime(now);
  }
  kindBoxes.concat([agentFilter, wholeBox, windowSelect]).forEach(function (c) {
    c.addEventListener('change', readFilters);
  });

  /* The Gantt chart's tooltip: the segment, marks and Replies under the pointer. */
  var rows = (gantt.getAttribute('data-rows') || '').split(' ').map(parseFloat);
  var rowHeight = parseFloat(gantt.getAttribute('data-row'));
  var tip = document.getElementById('cp-gantt-tip');
  gantt.addEventListener('mousemove', function (ev) {
    var r = gantt.getBoundingClientRect(), x = ev.clientX - r.left, y = ev.clientY - r.top;
    var t = (x - left) / pps, i = -1, lines = [];
    rows.forEach(function (top, k) { if (y >= top && y < top + rowHeight) i = k; });
    if (i >= 0 && t >= 0 && t <= D.duration) {
      var a = D.agents[i], s = segmentAt(a, t), near = 7 / pps;
      lines.push(a.id + ' ' + D.states[s[2]][0] + ' ' + secs(s[0]) + '–' + secs(s[1]) + ' s' +
                 (s[3] ? (s[2] === 2 ? ' serving ' : ' helped by ') + s[3] : ''));
      a.marks.forEach(function (m) { if (Math.abs(m[0] - t) <= near) lines.push(secs(m[0]) + ' s: ' + m[2]); });
      links.forEach(function (l) {
        if (l[3] >= 0 && (l[0] === i || l[1] === i) && Math.abs(l[3] - t) <= 3 / pps)
          lines.push(D.agents[l[1]].id + ' replies to ' + D.agents[l[0]].id + ' at ' + secs(l[3]) + ' s');
      });
    }
    if (!lines.length) { tip.style.display = 'none'; return; }
    tip.textContent = lines.join('\n');
    tip.style.display = 'block';
    tip.style.left = (x + 14 + gantt.offsetLeft) + 'px';
    tip.style.top = (y + 14 + gantt.offsetTop) + 'px';
  });
  gantt.addEventListener('mouseleave', function () { tip.style.display = 'none'; });

  playButton.addEventListener('click', function () { if (playing) stop(); else play(); });
  slider.addEventListener('input', function () { setTime(parseFloat(slider.value)); });
  gantt.addEventListener('click', function (ev) {
    var r = gantt.getBoundingClientRect();
    var t = (ev.clientX - r.left - left) / pps;
    if (t >= 0) setTime(t);
  });
  document.addEventListener('keydown', function (ev) {
    if (ev.key === ' ' && ev.target === document.body) {
      ev.preventDefault();
      if (playing) stop(); else play();
    }
  });
  document.getElementById('cp-show-paths').addEventListener('change', function (ev) {
    map.classList.toggle('hide-paths', !ev.target.checked);
  });
  document.getElementById('cp-show-links').addEventListener('change', function (ev) {
    map.classList.toggle('show-links', ev.target.checked);
    setTime(now);
  });
  /* report.html#t=42 opens the replay at 42 s (a link to a moment for an issue thread). */
  var m = /[#&]t=([0-9.]+)/.exec(window.location.hash);
  now = m ? parseFloat(m[1]) : 0;
  readFilters();
  window.coupletReport = { setTime: setTime, time: function () { return now; }, ready: true };
})();
)js";

}  // namespace

const char* replay_script() {
  return kScript;
}

}  // namespace couplet::report
