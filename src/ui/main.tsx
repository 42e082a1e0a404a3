/**
 * The app's entry. For now a small page that runs the simulation core in a Web Worker on the
 * motions shipped in public/motions and shows what it recognized; the palette, 3D view and
 * timeline (issues 3 and 4) will replace it.
 */
import { StrictMode, useState } from 'react';
import { createRoot } from 'react-dom/client';
import type { SimulateResponse } from '../worker/simulate.worker';

const MOTIONS = ['101a', '203c', '105b', '5132d'];

function simulate(name: string): Promise<SimulateResponse> {
  return fetch(`${import.meta.env.BASE_URL}motions/diving/${name}.json`)
    .then((r) => r.json())
    .then(
      (motion) =>
        new Promise<SimulateResponse>((resolve) => {
          const worker = new Worker(new URL('../worker/simulate.worker.ts', import.meta.url), {
            type: 'module',
          });
          worker.onmessage = (e: MessageEvent<SimulateResponse>) => {
            resolve(e.data);
            worker.terminate();
          };
          worker.postMessage({ motion });
        }),
    );
}

function App() {
  const [result, setResult] = useState<{ name: string; response: SimulateResponse } | null>(null);
  const [busy, setBusy] = useState(false);
  const run = (name: string) => {
    setBusy(true);
    simulate(name).then((response) => {
      setResult({ name, response });
      setBusy(false);
    });
  };
  return (
    <main
      style={{ fontFamily: 'system-ui, sans-serif', maxWidth: 720, margin: '2rem auto', padding: '0 1rem' }}
    >
      <h1>Animation Palette</h1>
      <p>
        Physically simulated platform dives. Pick a dive to simulate it in your browser (1 ms steps, in a
        worker).
      </p>
      <p>
        {MOTIONS.map((m) => (
          <button key={m} onClick={() => run(m)} disabled={busy} style={{ marginRight: 8 }}>
            {m.toUpperCase()}
          </button>
        ))}
      </p>
      {busy && <p>Simulating…</p>}
      {result && (
        <pre aria-label="result">
          {result.response.ok
            ? `${result.response.report.code}: ${result.response.report.name}\n` +
              JSON.stringify(result.response.report, null, 2)
            : `Error: ${result.response.error}`}
        </pre>
      )}
    </main>
  );
}

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
