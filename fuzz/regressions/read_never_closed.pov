#fopen Out "data.txt" write
#write (Out, "\"text\",", 5, ",", <1, 2, 3>, "\n")
#fclose Out
#fopen In "data.txt" read
#read (In, Text, Number, major_Math_INC_OMnector, Number }
