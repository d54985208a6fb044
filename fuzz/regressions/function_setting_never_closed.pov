// The render fuzzer: an unsupported global setting written as a function whose
// parameter list never closes looped forever at the end of the file.
global_settings { assumed_gamma 1 function(x, frequency
  function(x, y  { sphere { 0, 1 } }
