#pragma once
// A fixture of structure.module_order_catches_an_upward_include.
