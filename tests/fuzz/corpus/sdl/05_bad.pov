sphere { 0, -1 }
radiosity { }
