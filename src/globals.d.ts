// The page's automation hook (src/main.js; docs/maintaining.md describes each member).
interface Window {
  demo: {
    ready: Promise<void>;
    firstFrame: Promise<void>;
    /** The panels filled and shown in their fonts: the page's layout after loading. */
    filled: Promise<void>;
    get(): import('./scene/state.js').State;
    set(patch: unknown): Promise<{ messages: string[] }>;
    settled(): Promise<void>;
    /** Whether a drawn picture still waits to be described (src/ui/picture-description.js). */
    describing(): boolean;
    scene(): import('./scene/scene.js').Scene | null;
    stats(): Record<string, number>;
    /** Where the renderer's engine draws: the render worker, or the page (the fallback). */
    readonly renderer: 'worker' | 'main' | null;
    messages(): string[];
    inspected(): object | null;
    play(on?: boolean): void;
    playing(): boolean;
    practice: {
      on(): boolean;
      ready(): Promise<void>;
      exercise(): import('./practice/exercise.js').Exercise | null;
      score(): { tried: number; right: number; firstTry: number } | null;
      generate(kind: string, seed: number): Promise<import('./practice/exercise.js').Exercise>;
    };
  };
}

// KaTeX's HTML for each piece of the equation, typeset at build time (vite.config.js).
declare module 'virtual:typeset-equation' {
  const html: Record<string, string | null>;
  export default html;
}
