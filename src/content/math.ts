// TeX → HTML + MathML with KaTeX at build time, and TeX → plain words for alt text and slugs.
import katex from 'katex';

export interface TexResult {
  html: string;
  /** Set when KaTeX refused the TeX: the message and the 0-based line offset inside the TeX where it failed. */
  error?: { message: string; lineOffset: number };
  warnings: string[];
}

/**
 * Renders one formula. KaTeX runs with throwOnError, so a parse error is caught here and returned
 * (the caller adds file:line); the HTML is then an inert `.katex-error` span holding the escaped TeX.
 */
export function renderTex(tex: string, displayMode: boolean): TexResult {
  const warnings: string[] = [];
  if (/\\(tag|label)\b/.test(tex)) {
    return failed(tex, displayMode, 'no \\tag or \\label: number an equation with `$$ {#eq-6.N}` on its closing line', offsetLine(tex, tex.search(/\\(tag|label)\b/)));
  }
  try {
    const html = katex.renderToString(tex, {
      displayMode,
      output: 'htmlAndMathml',
      throwOnError: true,
      trust: false,
      strict: (code: string, message: string) => {
        warnings.push(`${code}: ${message}`);
        return 'ignore';
      },
    });
    // The TeX source annotation only serves copy-TeX scripts, which we do not ship: ~10% of the page's bytes.
    return { html: html.replace(/<annotation encoding="application\/x-tex">[\s\S]*?<\/annotation>/g, ''), warnings };
  } catch (err) {
    const e = err as { message?: string; rawMessage?: string; position?: number };
    const message = (e.rawMessage ?? e.message ?? String(err)).replace(/^KaTeX parse error: /, '');
    return failed(tex, displayMode, `KaTeX: ${message}`, offsetLine(tex, e.position ?? 0));
  }
}

function failed(tex: string, displayMode: boolean, message: string, lineOffset: number): TexResult {
  const tag = displayMode ? 'div' : 'span';
  return { html: `<${tag} class="katex-error" title="${escapeHtml(message)}">${escapeHtml(tex)}</${tag}>`, error: { message, lineOffset }, warnings: [] };
}

function offsetLine(tex: string, position: number): number {
  return (tex.slice(0, Math.max(0, position)).match(/\n/g) ?? []).length;
}

export function escapeHtml(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

const SYMBOLS: Record<string, string> = {
  alpha: 'α', beta: 'β', gamma: 'γ', delta: 'δ', epsilon: 'ε', varepsilon: 'ε', zeta: 'ζ', eta: 'η', theta: 'θ',
  vartheta: 'ϑ', iota: 'ι', kappa: 'κ', lambda: 'λ', mu: 'μ', nu: 'ν', xi: 'ξ', pi: 'π', rho: 'ρ', sigma: 'σ',
  tau: 'τ', upsilon: 'υ', phi: 'φ', varphi: 'φ', chi: 'χ', psi: 'ψ', omega: 'ω', Gamma: 'Γ', Delta: 'Δ',
  Theta: 'Θ', Lambda: 'Λ', Xi: 'Ξ', Pi: 'Π', Sigma: 'Σ', Phi: 'Φ', Psi: 'Ψ', Omega: 'Ω',
  times: '×', cdot: '·', pm: '±', mp: '∓', circ: '∘', deg: '°', infty: '∞', to: '→', rightarrow: '→',
  leftarrow: '←', mapsto: '↦', langle: '⟨', rangle: '⟩', leq: '≤', le: '≤', geq: '≥', ge: '≥', neq: '≠',
  ne: '≠', approx: '≈', equiv: '≡', perp: '⊥', parallel: '∥', partial: '∂', nabla: '∇', sqrt: '√',
  ldots: '…', cdots: '⋯', dots: '…', lVert: '‖', rVert: '‖', Vert: '‖', '|': '‖', top: 'ᵀ',
};

/** A formula as plain words for alt text and slugs: `\mathbf{v}_{yz}` → `v_yz`, `\theta` → `θ`. */
export function texToPlain(tex: string): string {
  return tex
    .replace(/\\(?:mathbf|mathrm|mathit|boldsymbol|bm|text|textbf|textit|operatorname|hat|vec|bar|tilde|overline)\s*\{([^{}]*)\}/g, '$1')
    .replace(/\\frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}/g, '$1/$2')
    .replace(/\\([A-Za-z]+|\|)/g, (_, name: string) => SYMBOLS[name] ?? (/^(left|right|big|Big|bigg|Bigg|quad|qquad|displaystyle|tfrac|dfrac|frac|,|;|!)$/.test(name) ? '' : name))
    .replace(/\\[,;:! ]/g, ' ')
    .replace(/\^\{?T\}?/g, 'ᵀ')
    .replace(/[{}]/g, '')
    .replace(/&/g, ' ')
    .replace(/\s+/g, ' ')
    .trim();
}
