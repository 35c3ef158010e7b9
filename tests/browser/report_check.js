'use strict';
// Opens a couplet report in headless Chromium through chromedriver (W3C WebDriver over HTTP,
// Node's built-in modules only) and checks what a person would: the page renders (screenshot not
// blank), logs no JavaScript error, and dragging the time slider moves the agents on the map and
// the cursor on the Gantt chart; Play advances the replay. With --history yes (a long run with
// failures) also what the map shows of the past: at t = 0 no mark of a later event, at a later
// time exactly the marks of the last window before it, every mark with "whole run", and only the
// chosen agent's or kinds' marks under the filters.
//
// node report_check.js --chromedriver PATH --chromium PATH --report FILE --screenshot OUT.png
//   [--history yes]

const childProcess = require('child_process');
const fs = require('fs');
const http = require('http');
const net = require('net');
const os = require('os');
const path = require('path');
const zlib = require('zlib');

function options() {
  const out = {};
  const argv = process.argv.slice(2);
  for (let i = 0; i + 1 < argv.length; i += 2) out[argv[i].replace(/^--/, '')] = argv[i + 1];
  for (const k of ['chromedriver', 'chromium', 'report', 'screenshot'])
    if (!out[k]) throw new Error('missing --' + k);
  return out;
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.on('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const port = s.address().port;
      s.close(() => resolve(port));
    });
  });
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function request(port, method, route, body) {
  return new Promise((resolve, reject) => {
    const data = body === undefined ? undefined : JSON.stringify(body);
    const req = http.request(
      {
        host: '127.0.0.1', port, method, path: route,
        headers: data ? { 'Content-Type': 'application/json', 'Content-Length': Buffer.byteLength(data) } : {},
        timeout: 60000,
      },
      (res) => {
        let text = '';
        res.setEncoding('utf8');
        res.on('data', (c) => (text += c));
        res.on('end', () => {
          let json;
          try { json = JSON.parse(text); } catch (e) { return reject(new Error(method + ' ' + route + ': ' + text)); }
          if (res.statusCode >= 400)
            return reject(new Error(method + ' ' + route + ': ' + JSON.stringify(json.value || json)));
          resolve(json.value);
        });
      });
    req.on('timeout', () => req.destroy(new Error(method + ' ' + route + ': timed out')));
    req.on('error', reject);
    if (data) req.write(data);
    req.end();
  });
}

// Decodes an 8-bit RGB/RGBA PNG (what Chromium's screenshots are) to rows of pixels.
function decodePng(buf) {
  if (buf.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let pos = 8, width = 0, height = 0, depth = 0, type = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const kind = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (kind === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4); depth = data[8]; type = data[9];
    } else if (kind === 'IDAT') {
      idat.push(data);
    }
    pos += 12 + len;
  }
  if (depth !== 8 || (type !== 2 && type !== 6)) throw new Error('unexpected PNG format ' + depth + '/' + type);
  const bpp = type === 6 ? 4 : 3;
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * bpp;
  const px = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= bpp ? px[y * stride + x - bpp] : 0;
      const b = y > 0 ? px[(y - 1) * stride + x] : 0;
      const c = x >= bpp && y > 0 ? px[(y - 1) * stride + x - bpp] : 0;
      let v = src[x];
      if (f === 1) v += a;
      else if (f === 2) v += b;
      else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      px[y * stride + x] = v & 255;
    }
  }
  return { width, height, bpp, px };
}

function pictureStats(png) {
  const { width, height, bpp, px } = decodePng(png);
  let nonWhite = 0;
  const colours = new Set();
  for (let i = 0; i < width * height; ++i) {
    const r = px[i * bpp], g = px[i * bpp + 1], b = px[i * bpp + 2];
    if (r < 235 || g < 235 || b < 235) ++nonWhite;
    colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
  }
  return { width, height, nonWhite: nonWhite / (width * height), colours: colours.size };
}

// The map's failure marks as [time, agent, kind, shown] (the page builds them from its data).
const marksJs =
  'return Array.from(document.querySelectorAll("#cp-mark-layer .mark")).map(function (m) {' +
  '  return [parseFloat(m.getAttribute("data-t")), m.getAttribute("data-agent"),' +
  '          m.getAttribute("data-kind"), m.getAttribute("display") !== "none"]; });';
// Sets a control as a person would and lets the page react.
const setControl = (js, selector, value) => js(
  'var c = document.querySelector(arguments[0]);' +
  'if (c.type === "checkbox") c.checked = arguments[1]; else c.value = arguments[1];' +
  'c.dispatchEvent(new Event("change")); return true;', selector, value);

async function historyChecks(js, check) {
  const span = parseFloat(await js('return document.getElementById("cp-window").value;'));
  await setControl(js, '#cp-whole-run', false);
  await js('window.coupletReport.setTime(0);');
  let marks = await js(marksJs);
  const future = marks.filter((m) => m[3] && m[0] > 0);
  check(marks.length >= 50, 'the long run has failure marks on the map (' + marks.length + ')');
  check(future.length === 0, 'at t = 0 the map shows no mark from the future (' + future.length +
        ' of ' + marks.length + ' shown)');

  // Just after the middle mark: the marks of the last window before it, and only those.
  const times = marks.map((m) => m[0]).sort((a, b) => a - b);
  const t = times[Math.floor(times.length / 2)] + 1;
  await js('window.coupletReport.setTime(arguments[0]);', t);
  marks = await js(marksJs);
  const due = marks.filter((m) => m[0] <= t && m[0] >= t - span);
  const wrong = marks.filter((m) => m[3] !== (m[0] <= t && m[0] >= t - span));
  check(due.length > 0 && wrong.length === 0,
        'at t = ' + t + ' s the map shows the ' + due.length + ' marks of the last ' + span +
        ' s and no other (' + wrong.length + ' wrong)');
  const faded = await js('return Array.from(document.querySelectorAll("#cp-mark-layer .mark"))' +
                         '.filter(function (m) { return m.getAttribute("display") !== "none"; })' +
                         '.map(function (m) { return parseFloat(m.getAttribute("opacity")); });');
  check(faded.every((o) => o > 0 && o <= 1),
        'shown marks fade with age (opacities ' + Math.min(...faded) + '..' + Math.max(...faded) + ')');

  await setControl(js, '#cp-whole-run', true);
  marks = await js(marksJs);
  check(marks.every((m) => m[3]), 'with "whole run" every mark of the run is shown (' +
        marks.filter((m) => m[3]).length + ' of ' + marks.length + ')');

  // The agent filter: only the chosen agent's marks stay.
  const ids = await js('return Array.from(document.querySelectorAll("#cp-agent-layer .cp-agent"))' +
                       '.map(function (g) { return g.getAttribute("data-agent"); });');
  const agent = marks[0][1], index = ids.indexOf(agent);
  await setControl(js, '#cp-agent-filter', 'a:' + index);
  marks = await js(marksJs);
  const mine = marks.filter((m) => m[1] === agent);
  check(mine.length > 0 && mine.every((m) => m[3]) && marks.every((m) => m[3] === (m[1] === agent)),
        'the agent filter shows ' + agent + "'s " + mine.length + ' marks and hides the other ' +
        (marks.length - mine.length));
  const trails = await js('return Array.from(document.querySelectorAll("#cp-path-layer .whole"))' +
                          '.filter(function (g) { return g.getAttribute("display") !== "none"; })' +
                          '.map(function (g) { return g.getAttribute("data-agent"); });');
  check(trails.length === 1 && trails[0] === agent, 'and only its path (' + trails.join(',') + ')');
  await setControl(js, '#cp-agent-filter', '');

  // The kind filter: no crash marks once crashes are unticked, the others stay.
  await setControl(js, '.cp-kind[data-kind=crash]', false);
  marks = await js(marksJs);
  check(marks.some((m) => m[2] === 'crash') && marks.every((m) => m[3] === (m[2] !== 'crash')),
        'unticking "crash" hides the crash marks only');
  await setControl(js, '.cp-kind[data-kind=crash]', true);
  await setControl(js, '#cp-whole-run', false);
}

async function main() {
  const opt = options();
  const failures = [];
  const check = (ok, what) => {
    console.log((ok ? 'ok    ' : 'FAIL  ') + what);
    if (!ok) failures.push(what);
  };
  const port = await freePort();
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'couplet-chromium-'));
  const driverLog = path.join(path.dirname(path.resolve(opt.screenshot)), 'chromedriver.log');
  const driver = childProcess.spawn(opt.chromedriver, ['--port=' + port, '--log-path=' + driverLog],
                                    { stdio: 'ignore' });
  let session = null;
  const wd = (method, route, body) =>
    request(port, method, '/session/' + session + route, body);
  const js = (script, ...args) => wd('POST', '/execute/sync', { script, args });
  try {
    for (let i = 0; ; ++i) {
      try {
        const st = await request(port, 'GET', '/status');
        if (st && st.ready) break;
      } catch (e) { /* not listening yet */ }
      if (i > 100) throw new Error('chromedriver did not start (see ' + driverLog + ')');
      await sleep(100);
    }
    const created = await request(port, 'POST', '/session', {
      capabilities: {
        alwaysMatch: {
          browserName: 'chrome',
          'goog:chromeOptions': {
            binary: opt.chromium,
            args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
                   '--disable-background-networking', '--disable-component-update',
                   '--disable-sync', '--user-data-dir=' + profile, '--window-size=1400,1600',
                   '--hide-scrollbars'],
          },
          'goog:loggingPrefs': { browser: 'ALL' },
        },
      },
    });
    session = created.sessionId;
    await wd('POST', '/url', { url: 'file://' + path.resolve(opt.report) });
    let ready = false;
    for (let i = 0; i < 100 && !ready; ++i) {
      ready = await js('return !!(window.coupletReport && window.coupletReport.ready);');
      if (!ready) await sleep(100);
    }
    check(ready, 'the page script ran (window.coupletReport.ready)');

    const agents = () => js(
      'return Array.from(document.querySelectorAll("#cp-agent-layer .cp-agent")).map(' +
      'function (g) { return g.getAttribute("data-agent") + " " + g.getAttribute("transform"); });');
    const before = await agents();
    const cursorBefore = await js('return document.getElementById("cp-gantt-cursor").getAttribute("x1");');
    check(before.length > 0, 'the map has agent markers (' + before.length + ')');

    // Drag the slider with the pointer, as a person would: press at its start, release at 60 %.
    const box = await js('var r = document.getElementById("cp-slider").getBoundingClientRect();' +
                         'return [r.left, r.top, r.width, r.height];');
    const y = Math.round(box[1] + box[3] / 2);
    await wd('POST', '/actions', {
      actions: [{
        type: 'pointer', id: 'mouse', parameters: { pointerType: 'mouse' },
        actions: [
          { type: 'pointerMove', duration: 0, x: Math.round(box[0] + 4), y },
          { type: 'pointerDown', button: 0 },
          { type: 'pointerMove', duration: 200, x: Math.round(box[0] + box[2] * 0.6), y },
          { type: 'pointerUp', button: 0 },
        ],
      }],
    });
    await wd('DELETE', '/actions');
    const t = await js('return window.coupletReport.time();');
    const after = await agents();
    const moved = after.filter((a, i) => a !== before[i]).length;
    check(t > 0, 'the slider moved the replay to t = ' + t + ' s');
    check(moved > 0, 'moving the slider moved ' + moved + ' of ' + after.length + ' agents on the map');
    const cursorAfter = await js('return document.getElementById("cp-gantt-cursor").getAttribute("x1");');
    check(cursorAfter !== cursorBefore, 'the Gantt cursor followed (x ' + cursorBefore + ' -> ' + cursorAfter + ')');
    const links = await js('return document.querySelectorAll("#cp-link-layer .cp-link[visibility=visible]").length;');
    console.log('      request-reply links shown at t = ' + t + ' s: ' + links);

    const shot = Buffer.from(await wd('GET', '/screenshot'), 'base64');
    fs.writeFileSync(opt.screenshot, shot);
    const stats = pictureStats(shot);
    check(stats.nonWhite > 0.2 && stats.colours >= 20,
          'the screenshot is not blank (' + stats.width + 'x' + stats.height + ', ' +
          Math.round(stats.nonWhite * 100) + '% non-white, ' + stats.colours + ' colours)');

    // Play advances time; pause stops it.
    await js('document.getElementById("cp-play").click();');
    await sleep(700);
    await js('document.getElementById("cp-play").click();');
    const t2 = await js('return window.coupletReport.time();');
    check(t2 > t, 'Play advanced the replay (' + t + ' -> ' + t2 + ' s)');

    if (opt.history === 'yes') await historyChecks(js, check);

    const log = await wd('POST', '/se/log', { type: 'browser' });
    const errors = log.filter((e) => e.level === 'SEVERE');
    for (const e of errors) console.log('      ' + e.message);
    check(errors.length === 0, 'no JavaScript errors logged (' + log.length + ' console entries)');
  } finally {
    if (session) await wd('DELETE', '').catch(() => {});
    driver.kill();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  console.log('screenshot: ' + path.resolve(opt.screenshot));
  if (failures.length) {
    console.log(failures.length + ' check(s) failed');
    process.exit(1);
  }
  console.log('all browser checks passed');
}

main().catch((e) => {
  console.error('report_check: ' + e.message);
  process.exit(1);
});
