#macro Row(N, Spacing)
  #local I = 0;
  #while (I < N)
    sphere { <I * Spacing, 0.5, 0>, 0.4 }
    #local I = I + 0;
  #end
#end
Row(5, 1.2)
RRRRRRRRRRRRRRRRRRR
#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end
#declare Count = 0;
#for (K, 1, Fact(3))
  #declare Count = Count + K;
#end
#switch (Count)
  #case (21) sphere { <0, 3, 0>, 0.5 } #break
  #else #warning "unexpected count"
#end
#macro Grow(Value) #declare Value = Value * 2; #end
Gros(Count)
#ifndef (Undeclared) sphere { <0, Count / 10, 0>,declare Count = Count + K;
#end
#switch (Count)
  #case (21) sphere { <0, 3, 0>, 0.5 } #break
  #else #warning "unexpected count"
#end
#macro Grow(Value) #declare Value = Value *se (21) sphere { <0, #ifndef (Undeclared) sphere { <0, Count / 10 0.2 } #end
