/**
 * What a message in the page is about. A problem stays on screen while it is true: a later
 * success of the same topic (a model shown, normals smoothed, an export saved) clears the
 * messages of that topic shown before that work started.
 */
export type MessageTopic = 'model' | 'hard-edges' | 'smoothing' | 'vertex-curvature' | 'export' | 'clipboard' | 'lesson';
