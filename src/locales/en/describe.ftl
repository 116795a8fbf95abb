## The picture described, for a reader who cannot see it (src/ui/describe-text.js): the canvas'
## description, and what a change did, announced once it settles. A place is one of nine: on the
## picture's 3×3 grid (upper-left, top, upper-right, left, center, right, lower-left, bottom,
## lower-right), or a side of the object seen from its middle. $axis is x, y or z.

# Shown until the first description is made.
describe-waiting = The picture is described here once it is drawn.
# $mesh: sphere, cube, torus, letter-f, teapot, or other (a file of the reader's).
describe-object = The picture shows { $mesh ->
        [sphere] a sphere
        [cube] a cube
        [torus] a torus, a ring
        [letter-f] the letter F
        [teapot] a teapot
       *[other] the model from your file
    }.
# $base, $elbow: the arm's two angles in degrees.
describe-arm = The picture shows a flat base with an arm on a joint, turned { $base }° on the base and bent { $elbow }° at the joint.
# $place: where the object's middle is in the picture.
describe-object-place = It sits { $place ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    } of the picture.
describe-turned = It is turned { $degrees }° about its { $axis } axis.
describe-pre-turned = Before it is scaled, it is turned { $degrees }° about its { $axis } axis.
# $factor: a decimal over 1.
describe-stretched = It is stretched to { $factor } times its length along { $axis }.
# $factor: a decimal under 1.
describe-squashed = It is squashed to { $factor } of its length along { $axis }.
describe-flattened = It is flattened along { $axis }: a scale of 0 makes it flat.
describe-uniform = It is scaled to { $factor } times its size in every direction.
describe-mirrored = It is mirrored: an odd number of its scales are negative, so it reads backwards.
describe-camera-yaw = The camera has orbited { $degrees }° to the { $side ->
        [left] left
       *[right] right
    }.
describe-camera-pitch = The camera looks from { $degrees }° { $side ->
        [below] below
       *[above] above
    }.
describe-nothing = Nothing of the object is in sight.
describe-failed = The picture could not be described.
# $label: what the half's label on the picture says, e.g. "M (naive)".
describe-half = { $side ->
        [left] The left half
       *[right] The right half
    } shows { $label }.
# A half whose label is hidden (a prediction not yet answered); its sentences follow.
describe-half-unnamed = { $side ->
        [left] The left half:
       *[right] The right half:
    }
describe-flat = No light adds diffuse light, so the object has one flat colour.
# $place: a side of the object.
describe-lit = It is brightest { $place ->
        [upper-left] toward the upper left
        [top] toward the top
        [upper-right] toward the upper right
        [left] toward the left
        [right] toward the right
        [lower-left] toward the lower left
        [bottom] toward the bottom
        [lower-right] toward the lower right
       *[center] in the middle
    }.
# $place: a side of the object (never the middle).
describe-dark-side = Its { $place ->
        [upper-left] upper left
        [top] top
        [upper-right] upper right
        [left] left
        [right] right
        [lower-left] lower left
        [bottom] bottom
       *[lower-right] lower right
    } side faces away from the light and is dark.
describe-dark-none = No part of it faces away from the light: it is lit all over.
describe-dark-all = It faces away from every light: only the ambient term lights it.
describe-dark-scattered = The parts that face away from the light are dark, in several places.
# $size: spot or sheen; $side: where it is on the object; $place: where it is in the picture.
describe-highlight = The highlight is { $size ->
        [spot] a small bright spot
       *[sheen] a broad sheen
    } { $side ->
        [upper-left] toward its upper left
        [top] toward its top
        [upper-right] toward its upper right
        [left] toward its left
        [right] toward its right
        [lower-left] toward its lower left
        [bottom] toward its bottom
        [lower-right] toward its lower right
       *[center] in its middle
    }, { $place ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    } of the picture.
# $place, $other: the two highlights' places in the picture.
describe-highlight-two = There are two highlights, about as bright, { $place ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    } and { $other ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    } of the picture.
# $count: 3 or more.
describe-highlight-many = There are highlights in { $count } places; the brightest is { $place ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    } of the picture.
describe-highlight-none = There is no highlight.
describe-error-view = The picture shows the normal error: the angle between the normal used and the correct one, as a colour.
describe-error-none = The error is 0° everywhere: every normal is right.
describe-error = The error is largest { $place ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    } of the picture: { $degrees }°.

## What a change did, announced once it settles.

# Before the changes in one half of a split view.
change-in-half = { $side ->
        [left] In the left half:
       *[right] In the right half:
    }
change-highlight-moved = The highlight moved { $place ->
        [upper-left] to the upper left
        [top] to the top
        [upper-right] to the upper right
        [left] to the left
        [right] to the right
        [lower-left] to the lower left
        [bottom] to the bottom
        [lower-right] to the lower right
       *[center] to the middle
    }.
change-highlight-side = The highlight moved on the object: it is now { $side ->
        [upper-left] toward its upper left
        [top] toward its top
        [upper-right] toward its upper right
        [left] toward its left
        [right] toward its right
        [lower-left] toward its lower left
        [bottom] toward its bottom
        [lower-right] toward its lower right
       *[center] in its middle
    }.
change-highlight-size = The highlight is now { $size ->
        [spot] a small bright spot
       *[sheen] a broad sheen
    }.
change-highlight-gone = The highlight is gone.
change-highlight-back = A highlight appeared { $place ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    }.
change-dark-moved = The dark side is now { $place ->
        [upper-left] the upper left
        [top] the top
        [upper-right] the upper right
        [left] the left
        [right] the right
        [lower-left] the lower left
        [bottom] the bottom
       *[lower-right] the lower right
    }.
change-dark-none = Now no part faces away from the light.
change-dark-all = Now every part faces away from the light.
change-dark-scattered = Now the dark parts are in several places.
change-error-moved = The error is now largest { $place ->
        [upper-left] in the upper left
        [top] at the top
        [upper-right] in the upper right
        [left] on the left
        [right] on the right
        [lower-left] in the lower left
        [bottom] at the bottom
        [lower-right] in the lower right
       *[center] in the middle
    }: { $degrees }°.
# $yaw, $pitch: whole degrees, never negative; the sides say which way.
change-camera = The camera has moved: it looks from { $yaw }° to the { $yawSide ->
        [left] left
       *[right] right
    } and { $pitch }° { $pitchSide ->
        [below] below
       *[above] above
    }.
change-camera-front = The camera is back in front: it looks at the object straight on.
change-camera-closer = The camera moved closer: the object looks bigger.
change-camera-farther = The camera moved away: the object looks smaller.
