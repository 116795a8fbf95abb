## Why the picture is empty or black, and what to change (the page's messages under the tour's box).
## $subject: "object" (one object) or "arm" (the base and the arm of the matrix stack's scene).

explain-point = Nothing to see: a scale of 0 on every axis squashes { $subject ->
    [arm] the base and the arm
   *[object] the object
} to a point (M = 0), which covers no pixels. Make at least two of scale S's x, y, z non-zero.
explain-line = Nothing to see: a scale of 0 on two axes squashes { $subject ->
    [arm] the base and the arm
   *[object] the object
} to a line (M has rank 1), which covers no pixels. Make at least two of scale S's x, y, z non-zero (one 0 is fine: a flat disc).
# $near: the camera's near plane's distance; $distance: the camera's distance from the origin
explain-behind = Nothing to see: { $subject ->
    [arm] the base and the arm are
   *[object] the object is
} behind the camera (or nearer than its near plane, { $near } in front of the eye). Move it back in front with translate T toward 0: the camera looks at the origin from { $distance } away.
explain-inside = Nothing to see: { $subject ->
    [arm] the base and the arm are
   *[object] the object is
} around the camera. Only a surface's outside is drawn (its inside faces turn away from the eye and are culled). Move it away with translate T, or shrink it with scale S.
# $angle: the camera's field of view in degrees
explain-outside = Nothing to see: { $subject ->
    [arm] the base and the arm are
   *[object] the object is
} outside the view (the camera sees { $angle }° around the origin). Bring it back toward the centre with translate T, or turn the camera.
explain-edge-on = Nothing to see: a scale of 0 flattens { $subject ->
    [arm] the base and the arm
   *[object] the object
} into a plane (M has rank 2), and the eye lies in that plane, so the flat shape is seen edge-on, a line with no width. Turn it (rotate R, e.g. y = 30°), orbit the camera (yaw°, pitch°), or make the scale S that is 0 non-zero.
explain-tiny = Almost nothing to see: { $subject ->
    [arm] the base and the arm are
   *[object] the object is
} smaller than one pixel of the picture (too small or too far away). Make scale S larger, or bring the camera nearer (distance).

explain-terms-off = The object is black: all three terms of I = I_a + I_d + I_s are switched off. Switch a term on (the I_a, I_d, I_s boxes).
# $lights: "none" (no light is on) or "zero" (the lights' colours times the material's are 0);
# $ambient: "on" or "off" (the ambient term's box)
explain-black = The object is black: no term of I = I_a + I_d + I_s adds any light ({ $lights ->
    [none] no light is on
   *[zero] each light's colours times the material's are 0 for the terms that are on
}, and { $ambient ->
    [on] the global ambient g_a is 0
   *[off] the ambient term is off
}). Turn a light on (or raise its colours and the material's), or raise g_a with the ambient term on.
# $total: the brightest colour a pixel can have; $lights: "none" (no light is on) or "some";
# $added: what the lights add at most; $ambient: "on" or "off"; $global: g_a·m_a; $ga: g_a; $ma: m_a.
# Each colour is one number (grey) or a vector (r, g, b).
explain-nearly-black = The object is nearly black: no pixel can be brighter than { $total } of 1 (I = I_a + I_d + I_s at its largest), since { $lights ->
    [none] no light is on
   *[some] the lights add at most { $added } (their colours times the material's, for the terms that are on)
}, and { $ambient ->
    [on] g_a·m_a is only { $global } (g_a { $ga }, m_a { $ma })
   *[off] the ambient term is off
}. { $lights ->
    [none] Turn a light on (its "on" box under Lights), or { $ambient ->
        [on] raise g_a (global ambient) or m_a (ambient)
       *[off] switch the ambient term I_a on
    }
   *[some] Raise a light's l_d,i (diffuse) or the material's m_d (diffuse), or { $ambient ->
        [on] raise g_a (global ambient) or m_a (ambient)
       *[off] switch the ambient term I_a on
    }
}.
# A colour as a vector: $r, $g, $b are numbers of 1
explain-color = ({ $r }, { $g }, { $b })
