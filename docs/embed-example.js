// The host side of the embed's message protocol (README: "Talking to an embed").
const frame = document.getElementById('lambda-mu');
const reported = document.getElementById('reported');
const send = (command, extra = {}) => frame.contentWindow.postMessage({ protocol: 'shape-splines', version: 1, command, ...extra }, '*');

addEventListener('message', (e) => {
  if (e.source !== frame.contentWindow || e.data?.protocol !== 'shape-splines') return;
  const m = e.data;
  if (m.event === 'ready' || m.event === 'change' || m.event === 'state') reported.textContent = `${m.event}: ${m.state}`;
  if (m.event === 'state' && m.notices.length) reported.textContent += ` (${m.notices.join(' ')})`;
});
document.getElementById('set-a').addEventListener('click', () => send('setState', { state: 'v=2&family=lambda_mu&g=0.5,-1' }));
document.getElementById('set-b').addEventListener('click', () => send('setState', { state: 'v=2&family=lambda_mu&g=-2,1' }));
document.getElementById('get').addEventListener('click', () => send('getState'));

// The element (README: "The Web Component"): its change event and its state property.
const element = document.getElementById('element-r3');
const elementReported = document.getElementById('element-reported');
element.addEventListener('change', (e) => {
  if (e.detail.final) elementReported.textContent = `change: ${e.detail.state}`;
});
document.getElementById('element-set').addEventListener('click', () => (element.state = 'v=2&family=lambda_mu&deg=3&g=3,0.5'));
