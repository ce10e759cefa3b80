
intersection{sphere{<0,0,0>2}}merge{sphere{<0,0,3333333e33>2}}