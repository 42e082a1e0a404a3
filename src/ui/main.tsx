/**
 * The app's entry: Animation Palette. Starts the simulation worker, stands the diver on the 10 m
 * platform, sets up the offline refiner, installs the test hook and renders the page.
 */
import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { SimulationClient } from '../worker/client';
import { sessionStore } from '../state/sessionStore';
import { App } from './App';
import { DriverContext, RefinerContext } from './driverContext';
import { OfflineRefiner } from './offlineRefiner';
import { offlineStore } from '../state/offlineStore';
import { OnlineSessionDriver } from './onlineSession';
import { installTestHook } from './testHook';
import './styles.css';

const client = SimulationClient.create();
const driver = new OnlineSessionDriver(client, sessionStore);
const refiner = new OfflineRefiner(client, driver, offlineStore, sessionStore);
installTestHook(driver, refiner);
void driver.restart();

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <DriverContext.Provider value={driver}>
      <RefinerContext.Provider value={refiner}>
        <App />
      </RefinerContext.Provider>
    </DriverContext.Provider>
  </StrictMode>,
);
