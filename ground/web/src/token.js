// The commanding token: from the page's address (?token=...) once, then kept in sessionStorage
// (this tab only) and taken out of the address bar so it does not end up in a screenshot or a
// bookmark; or typed into the token field. Without one the page is read-only.
const KEY = 'gondola-token';
const listeners = [];

export function initialToken() {
  const url = new URL(window.location.href);
  const fromUrl = url.searchParams.get('token');
  if (fromUrl) {
    sessionStorage.setItem(KEY, fromUrl);
    url.searchParams.delete('token');
    history.replaceState(null, '', url.pathname + url.search + url.hash);
  }
  return sessionStorage.getItem(KEY) || '';
}

export function token() { return sessionStorage.getItem(KEY) || ''; }

export function setToken(value) {
  if (value) sessionStorage.setItem(KEY, value);
  else sessionStorage.removeItem(KEY);
  for (const fn of listeners) fn(value);
}

export function onTokenChange(fn) { listeners.push(fn); }
