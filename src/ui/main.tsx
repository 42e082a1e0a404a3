/**
 * The app's entry: the online mode of Animation Palette. Starts the simulation worker, stands the
 * diver on the 10 m platform, installs the test hook and renders the page.
 */
import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { SimulationClient } from '../worker/client';
import { sessionStore } from '../state/sessionStore';
import { App } from './App';
import { DriverContext } from './driverContext';
import { OnlineSessionDriver } from './onlineSession';
import { installTestHook } from './testHook';
import './styles.css';

const driver = new OnlineSessionDriver(SimulationClient.create(), sessionStore);
installTestHook(driver);
void driver.restart();

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <DriverContext.Provider value={driver}>
      <App />
    </DriverContext.Provider>
  </StrictMode>,
);
