#include "scenes/category.h"

#include <catch2/catch.hpp>

using mjnav::scenes::MapImportedName;
using mjnav::scenes::MapSweetHomeCategory;

TEST_CASE("Sweet Home 3D names map to the right categories", "[scenes]") {
  CHECK(MapSweetHomeCategory("Washbasin", "Bathroom", false) == "Sink");
  CHECK(MapSweetHomeCategory("Sink cabinet", "Kitchen", false) == "Sink");
  CHECK(MapSweetHomeCategory("Double vanity", "Bathroom", false) == "Sink");
  CHECK(MapSweetHomeCategory("Table", "Kitchen", false) == "Table");
  CHECK(MapSweetHomeCategory("Coffee table", "Living room", false) == "Table");
  CHECK(MapSweetHomeCategory("Glass table", "Living room", false) == "Table");
  CHECK(MapSweetHomeCategory("Corner sofa", "Living room", false) == "Couch");
  CHECK(MapSweetHomeCategory("Futon couch", "Living room", false) == "Couch");
  CHECK(MapSweetHomeCategory("Large fridge", "Kitchen", false) == "Refrigerator");
  CHECK(MapSweetHomeCategory("Microwave", "Kitchen", false) == "Microwave");
  CHECK(MapSweetHomeCategory("TV 16:9", "Living room", false) == "TV");
  CHECK(MapSweetHomeCategory("Wall flat TV", "Living room", false) == "TV");
  CHECK(MapSweetHomeCategory("Exterior door", "Doors and windows", true) == "Exit");
  CHECK(MapSweetHomeCategory("Door", "Doors and windows", true) == "Exit");
  CHECK(MapSweetHomeCategory("Toilets unit", "Bathroom", false) == "Toilet");
  CHECK(MapSweetHomeCategory("Corner bathtub", "Bathroom", false) == "Bathtub");
  CHECK(MapSweetHomeCategory("Iron bed", "Bedroom", false) == "Bed");
  CHECK(MapSweetHomeCategory("Bar stool", "Kitchen", false) == "Chair");
  CHECK(MapSweetHomeCategory("Wardrobe", "Bedroom", false) == "Cabinet");
  CHECK(MapSweetHomeCategory("Bedside table", "Bedroom", false) == "Cabinet");
  CHECK(MapSweetHomeCategory("TV stand", "Living room", false) == "Cabinet");
  CHECK(MapSweetHomeCategory("Glass door cabinet", "Living room", false) == "Cabinet");
  // Look-alikes that are not what their words say.
  CHECK(MapSweetHomeCategory("Table tennis bat", "Miscellaneous", false) == "");
  CHECK(MapSweetHomeCategory("Table tennis", "Miscellaneous", false) == "");
  CHECK(MapSweetHomeCategory("Table fan", "Miscellaneous", false) == "");
  CHECK(MapSweetHomeCategory("Pool table", "Miscellaneous", false) == "");
  CHECK(MapSweetHomeCategory("TV remote control", "Miscellaneous", false) == "");
  CHECK(MapSweetHomeCategory("Toilet paper dispenser", "Bathroom", false) == "");
  CHECK(MapSweetHomeCategory("Bathmat", "Bathroom", false) == "");
  CHECK(MapSweetHomeCategory("Garage door", "Doors and windows", true) == "");
  CHECK(MapSweetHomeCategory("Door", "Doors and windows", false) == "");  // not a door model
  CHECK(MapSweetHomeCategory("Chair", "Exterior", false) == "");           // garden furniture
  CHECK(MapSweetHomeCategory("Sitting male", "Characters", false) == "");
  CHECK(MapSweetHomeCategory("Armchair ottoman", "Living room", false) == "");
  CHECK(MapSweetHomeCategory("Deck chair", "Living room", false) == "");
}

TEST_CASE("names of imported parts map to categories, English and German", "[scenes]") {
  CHECK(MapImportedName("Sofa_01") == "Couch");
  CHECK(MapImportedName("Fridge") == "Refrigerator");
  CHECK(MapImportedName("Doppelbett") == "Bed");
  CHECK(MapImportedName("Kuechenschra...") == "Cabinet");
  CHECK(MapImportedName("Buerotisch") == "Desk");
  CHECK(MapImportedName("Esstisch") == "Table");
  CHECK(MapImportedName("Buerostuhl") == "Chair");
  CHECK(MapImportedName("Waschbecken-1") == "Sink");
  CHECK(MapImportedName("WC") == "Toilet");
  CHECK(MapImportedName("Badewanne") == "Bathtub");
  CHECK(MapImportedName("K\xc3\xbchlschrank") == "Refrigerator");  // umlaut spelt out
  CHECK(MapImportedName("Haustuer") == "Exit");
  CHECK(MapImportedName("bathroom_floor") == "");  // "bath" only as a whole word
  CHECK(MapImportedName("Duschwanne") == "");      // a shower tray is no bathtub
  CHECK(MapImportedName("Laufband") == "");
}
