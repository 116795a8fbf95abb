## Der Text der Beleuchtungsgleichung (src/ui/equation-source.js, equation.js) und ihr Menü „zeigen“
## (src/ui/term-view.js). Ein `{ $name }` ist eine gesetzte Formel; `*x*` ist ein Symbol in Kursivschrift.

equation-badge-off = aus
equation-term-off = (aus)
equation-badge-error-view = Fehleransicht
equation-badge-wrong = falsch
equation-badge-untransformed = untransformiert
equation-idle-note = In der Normalenfehler-Ansicht nicht ausgewertet: Das Bild zeigt den Winkel θ oben, nicht die Beleuchtung.
equation-error-angle = { $theta } an jedem Pixel, zwischen der Normale, mit der die Seite beleuchten würde (*n̂* unten), und der korrekten *N* n, beide über das Dreieck interpoliert (berechnet als atan2(|a×b|, a·b), exakt nahe 0°), abgebildet auf die Farbskala von 0° bis 90°: Das Bild ist ein Winkel, keine Beleuchtung.
equation-light-direction = { $light } für ein Punktlicht, bei einem Richtungslicht die Einheitsrichtung zum Licht *i*
equation-upper-left = { $M } obere linke { $size }-Teilmatrix von { $MV }
equation-naive-note = die naive Wahl: falsch bei ungleichmäßiger Skalierung, die *M* n von der Normale der Fläche wegkippt; die richtige Matrix ist *N* = (*M*⁻¹)ᵀ
equation-object-note = die Normale im Objektraum, unverändert, wie auch immer *MV* dreht oder skaliert: Die Beleuchtung folgt dem Objekt nicht
equation-per-fragment = Pro Fragment ausgewertet (Phong-Shading): Die Position in Augkoordinaten und die Normale werden über jedes Dreieck interpoliert, *n̂* wird erneut normalisiert, und *I* wird an jedem Pixel berechnet.
equation-per-vertex = Pro Vertex ausgewertet (Gouraud-Shading): *I* wird an jedem Vertex berechnet und die Farben werden über jedes Dreieck interpoliert, sodass ein Glanzlicht zwischen den Vertices verschmiert oder verloren geht.

equation-show = zeigen
equation-show-all = alle Anteile
equation-show-ambient = nur ambienter Anteil
equation-show-diffuse = nur diffuser Anteil
equation-show-specular = nur spekularer Anteil
equation-show-mix = andere Mischung
