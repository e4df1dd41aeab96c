// Light/dark: follows the system until the reader chooses; the choice is remembered and passed to every figure.
// (theme-boot.js has already applied a remembered choice before first paint.)
export type Theme = 'light' | 'dark';

const KEY = 'tg-theme';
const root = document.documentElement;
const systemDark = matchMedia('(prefers-color-scheme: dark)');

export function currentTheme(): Theme {
  const chosen = root.getAttribute('data-theme');
  if (chosen === 'light' || chosen === 'dark') return chosen;
  return systemDark.matches ? 'dark' : 'light';
}

function apply(): void {
  const theme = currentTheme();
  for (const el of document.querySelectorAll('tg-figure')) {
    if (el.getAttribute('theme') !== theme) el.setAttribute('theme', theme);
  }
  document.querySelector('.theme-toggle')?.setAttribute('aria-pressed', String(theme === 'dark'));
}

export function setTheme(theme: Theme): void {
  root.setAttribute('data-theme', theme);
  try {
    localStorage.setItem(KEY, theme);
  } catch {
    // storage refused (private mode): the choice lasts for this page only
  }
  apply();
}

export function initTheme(): void {
  document.querySelector('.theme-toggle')?.addEventListener('click', () => setTheme(currentTheme() === 'dark' ? 'light' : 'dark'));
  systemDark.addEventListener('change', apply);
  addEventListener('storage', (e) => {
    if (e.key !== KEY) return;
    if (e.newValue === 'light' || e.newValue === 'dark') root.setAttribute('data-theme', e.newValue);
    else root.removeAttribute('data-theme');
    apply();
  });
  apply();
}
