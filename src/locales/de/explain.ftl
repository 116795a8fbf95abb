## Warum das Bild leer oder schwarz ist und was man ändern kann (die Meldungen unter dem Kasten der Tour).
## $subject: „object“ (ein Objekt) oder „arm“ (Basis und Arm der Szene des Matrix-Stacks).

explain-point = Nichts zu sehen: Eine Skalierung mit 0 auf allen Achsen drückt { $subject ->
    [arm] die Basis und den Arm
   *[object] das Objekt
} zu einem Punkt zusammen (M = 0), der keine Pixel bedeckt. Mach mindestens zwei der Werte x, y, z der Skalierung S ungleich null.
explain-line = Nichts zu sehen: Eine Skalierung mit 0 auf zwei Achsen drückt { $subject ->
    [arm] die Basis und den Arm
   *[object] das Objekt
} zu einer Linie zusammen (M hat Rang 1), die keine Pixel bedeckt. Mach mindestens zwei der Werte x, y, z der Skalierung S ungleich null (eine einzelne 0 ist in Ordnung: eine flache Scheibe).
explain-behind = Nichts zu sehen: { $subject ->
    [arm] Die Basis und der Arm liegen
   *[object] Das Objekt liegt
} hinter der Kamera (oder näher als ihre vordere Clipping-Ebene, { $near } vor dem Auge). Hol { $subject ->
    [arm] sie
   *[object] es
} mit der Verschiebung T Richtung 0 wieder nach vorn: Die Kamera blickt aus einer Entfernung von { $distance } auf den Ursprung.
explain-inside = Nichts zu sehen: { $subject ->
    [arm] Die Basis und der Arm umschließen
   *[object] Das Objekt umschließt
} die Kamera. Gezeichnet wird nur die Außenseite einer Oberfläche (ihre Innenflächen sind vom Auge abgewandt und werden verworfen). { $subject ->
    [arm] Schieb sie mit der Verschiebung T weg oder verkleinere sie mit der Skalierung S.
   *[object] Schieb es mit der Verschiebung T weg oder verkleinere es mit der Skalierung S.
}
explain-outside = Nichts zu sehen: { $subject ->
    [arm] Die Basis und der Arm liegen
   *[object] Das Objekt liegt
} außerhalb des Sichtfelds (die Kamera sieht { $angle }° um den Ursprung herum). Hol { $subject ->
    [arm] sie
   *[object] es
} mit der Verschiebung T zurück zur Mitte oder dreh die Kamera.
explain-edge-on = Nichts zu sehen: Eine Skalierung mit 0 drückt { $subject ->
    [arm] die Basis und den Arm
   *[object] das Objekt
} zu einer Ebene platt (M hat Rang 2), und das Auge liegt in dieser Ebene, also sieht man die flache Form genau von der Kante, als Linie ohne Breite. Dreh sie (Drehung R, z. B. y = 30°), lass die Kamera kreisen (yaw°, pitch°) oder mach den Wert der Skalierung S, der 0 ist, ungleich null.
explain-tiny = Fast nichts zu sehen: { $subject ->
    [arm] Die Basis und der Arm sind
   *[object] Das Objekt ist
} kleiner als ein Pixel des Bildes (zu klein oder zu weit weg). Vergrößere die Skalierung S oder hol die Kamera näher heran (Entfernung).

explain-terms-off = Das Objekt ist schwarz: Alle drei Anteile von I = I_a + I_d + I_s sind ausgeschaltet. Schalte einen Anteil ein (die Kästchen I_a, I_d, I_s).
explain-black = Das Objekt ist schwarz: Kein Anteil von I = I_a + I_d + I_s trägt Licht bei ({ $lights ->
    [none] kein Licht ist eingeschaltet
   *[zero] die Farben jedes Lichts mal die des Materials sind für die eingeschalteten Anteile 0
}, und { $ambient ->
    [on] das globale ambiente Licht g_a ist 0
   *[off] der ambiente Anteil ist ausgeschaltet
}). Schalte ein Licht ein (oder erhöhe seine Farben und die des Materials) oder erhöhe g_a bei eingeschaltetem ambientem Anteil.
explain-nearly-black = Das Objekt ist fast schwarz: Kein Pixel kann heller als { $total } von 1 sein (I = I_a + I_d + I_s im größten Fall), denn { $lights ->
    [none] kein Licht ist eingeschaltet
   *[some] die Lichter tragen höchstens { $added } bei (ihre Farben mal die des Materials, für die eingeschalteten Anteile)
}, und { $ambient ->
    [on] g_a·m_a ist nur { $global } (g_a { $ga }, m_a { $ma })
   *[off] der ambiente Anteil ist ausgeschaltet
}. { $lights ->
    [none] Schalte ein Licht ein (sein Kästchen „an“ unter den Lichtquellen) oder { $ambient ->
        [on] erhöhe g_a (globales ambientes Licht) oder m_a (ambient)
       *[off] schalte den ambienten Anteil I_a ein
    }
   *[some] Erhöhe l_d,i (diffus) eines Lichts oder m_d (diffus) des Materials oder { $ambient ->
        [on] erhöhe g_a (globales ambientes Licht) oder m_a (ambient)
       *[off] schalte den ambienten Anteil I_a ein
    }
}.
explain-color = ({ $r }; { $g }; { $b })
