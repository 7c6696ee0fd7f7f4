# furrow GUI
