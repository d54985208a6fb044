// reference: povray 240x180
// area_illumination.pov with area_illumination off: its lights' diffuse light and
// highlights come from their centres, dimmed by the share of the grid that reaches the
// point (the references of the two differ at 25.8 dB: the flag changes a third of the
// pixels visibly).
#declare Illumination = off;
#include "area_illumination.pov"
